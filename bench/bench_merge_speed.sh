#!/usr/bin/env bash
# Speed of `mvcs merge-file` on c3d_nefertiti.obj (100k faces) against the two diffs it
# implies (`mvcs diff --no-index BASE OURS` + `BASE THEIRS`), median of RUNS runs each,
# end to end (parse, match, write). The issue's target: merge <= 2x the two diffs.
#   bench/bench_merge_speed.sh [BUILD_DIR] [RUNS] [EDIT_OURS EDIT_THEIRS]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}; runs=${2:-3}; e1=${3:-sculpt}; e2=${4:-poke}
shared=$here/../shared
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$shared/tools/merge_case.py" "$shared/data/meshes/c3d_nefertiti.obj" "$work/c" "$e1" "$e2" 1 >/dev/null
/usr/bin/python3 - "$build/mvcs" "$work/c" "$runs" "$e1" "$e2" <<'PY'
import statistics, subprocess, sys, time
mvcs, d, runs, e1, e2 = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
def timed(args):
    t0 = time.perf_counter()
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    return time.perf_counter() - t0, p
merge, diffs = [], []
for _ in range(runs):
    t, p = timed([mvcs, "merge-file", f"{d}/base.obj", f"{d}/ours.obj", f"{d}/theirs.obj", "-o", f"{d}/out.obj"])
    merge.append(t); rc = p.returncode; summary = p.stdout.decode().strip()
    t1, _ = timed([mvcs, "diff", "--no-index", f"{d}/base.obj", f"{d}/ours.obj"])
    t2, _ = timed([mvcs, "diff", "--no-index", f"{d}/base.obj", f"{d}/theirs.obj"])
    diffs.append(t1 + t2)
m, dd = statistics.median(merge), statistics.median(diffs)
print(f"nefertiti {e1}/{e2}: merge-file median {m:.3f} s (exit {rc}), two diffs median {dd:.3f} s, ratio {m / dd:.2f} (target <= 2)")
print(f"  {summary[:160]}")
PY
/usr/bin/python3 "$shared/tools/mesh_equal.py" "$work/c/out.obj" "$work/c/expected.obj"
