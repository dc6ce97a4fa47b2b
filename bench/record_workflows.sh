#!/usr/bin/env bash
# Records one task done by several artists with Blender's own operators, for
# bench_compare.sh: OUT/artist0 (the author) ... OUT/artistN-1, each one OBJ per
# mesh-changing step plus steps.jsonl (../shared/tools/blender_workflow.py).
#
# Usage (from the repository root; Blender 3.4 from `bash scripts/setup.sh --tests`):
#   bench/record_workflows.sh OUT [STEPS] [ARTISTS] [TASK]
#     STEPS    recorder steps per artist (default 4400: about 1,000 snapshots each)
#     ARTISTS  how many (default 5: artist arguments 0 to 4)
#     TASK     the task's seed (default 21)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
OUT=${1:?usage: bench/record_workflows.sh OUT [STEPS] [ARTISTS] [TASK]}
STEPS=${2:-4400}
ARTISTS=${3:-5}
TASK=${4:-21}
command -v blender > /dev/null || { echo "blender not found: bash scripts/setup.sh --tests" >&2; exit 1; }
mkdir -p "$OUT"
for ((a = 0; a < ARTISTS; a++)); do
  rm -rf "$OUT/artist$a"
  blender -b --factory-startup --python "$ROOT/../shared/tools/blender_workflow.py" -- \
    "$OUT/artist$a" "$TASK" "$STEPS" 0.03 "$a" 2>&1 | grep '^WORKFLOW' || {
    echo "recording artist$a failed" >&2
    exit 1
  }
done
