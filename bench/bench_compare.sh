#!/usr/bin/env bash
# `mvcs compare` (CrossComp, issue 16) on recorded workflows: cold (nothing cached) and
# cached, with peak memory.
#
# Usage (from the repository root, after building):
#   bench/bench_compare.sh [BUILD_DIR] [TASK_DIR] [RUNS]
#     BUILD_DIR  holds mvcs (default build)
#     TASK_DIR   a folder of artist*/ sessions (default ../shared/data/workflows/scout-task,
#                five workflows of about 145 snapshots; bench/record_workflows.sh records
#                longer ones with Blender)
#     RUNS       timed runs per figure (default 3); the median is printed
#
# Each artist is imported with `import-sequence --branch`; "cold" is `compare --no-cache`
# (computes everything, writes nothing), "cached" a compare after one that stored the
# result. Targets (issue 16): 145-snapshot workflows cold <= 5 s, cached <= 0.5 s;
# 1,000-snapshot workflows cold <= 60 s.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
TASK=$(cd "${2:-$ROOT/../shared/data/workflows/scout-task}" && pwd)
RUNS=${3:-3}
MVCS=$BUILD/mvcs
[[ -x $MVCS ]] || { echo "missing $MVCS (build it first)" >&2; exit 1; }

export MVCS_AUTHOR_NAME=Bench MVCS_AUTHOR_EMAIL=bench@example.com MVCS_AUTHOR_DATE="@1700000000 +0000"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
"$MVCS" init -q
refs=()
for a in "$TASK"/artist*/; do
  name=$(basename "$a")
  "$MVCS" import-sequence "$a" --path ship.obj --branch "$name" -q
  refs+=("$name")
done
# The report's first line: "ship.obj: 5 workflows, 714 snapshots; labels ...".
snapshots=$("$MVCS" compare "${refs[@]}" --path ship.obj --no-cache | sed -n '1s/.* \([0-9]*\) snapshots.*/\1/p')

# median RUNS ARGS...: median wall seconds and the largest peak RSS (MB) of the runs.
median() {
  python3 - "$RUNS" "$MVCS" "$@" <<'PY'
import resource, statistics, subprocess, sys, time
runs, cmd = int(sys.argv[1]), sys.argv[2:]
times, peak = [], 0
for _ in range(runs):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    times.append(time.perf_counter() - t)
    peak = max(peak, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024)
print(f"{statistics.median(times):.3f} s (peak RSS {peak:.0f} MB)")
PY
}

echo "workflows: ${#refs[@]}, snapshots: $snapshots ($(nproc) cores)"
echo "cold:   $(median compare "${refs[@]}" --path ship.obj --no-cache)"
"$MVCS" compare "${refs[@]}" --path ship.obj > /dev/null
echo "cached: $(median compare "${refs[@]}" --path ship.obj)"
