#!/usr/bin/env bash
# Time and peak memory of `mvcs diff --no-index` (parse both files, match, print the
# summary) on the issue's speed cases, median of RUNS runs each.
#   bench/bench_diff_speed.sh MVCS SHARED [RUNS]
set -euo pipefail
mvcs=$1; shared=$2; runs=${3:-5}
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cases=("c3d_beast.obj sculpt" "c3d_nefertiti.obj sculpt+delete" "c3d_igea.ply sculpt" "c3d_igea.ply sculpt+delete")
for c in "${cases[@]}"; do
  set -- $c
  d=$work/$1-$2
  /usr/bin/python3 "$shared/tools/edit_pair.py" "$shared/data/meshes/$1" "$d" "$2" 1 >/dev/null
  /usr/bin/python3 - "$mvcs" "$d" "$runs" "$1" "$2" <<'PY'
import os, resource, statistics, subprocess, sys, time
mvcs, d, runs, mesh, kind = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], sys.argv[5]
times, peaks = [], []
for _ in range(runs):
    t0 = time.perf_counter()
    p = subprocess.Popen([mvcs, "diff", "--no-index", f"{d}/a.obj", f"{d}/b.obj"], stdout=subprocess.PIPE)
    out, _ = p.communicate()
    _, status, usage = os.wait4(p.pid, 0) if False else (0, p.returncode, None)
    times.append(time.perf_counter() - t0)
    peaks.append(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024)
print(f"{mesh:20s} {kind:14s} median {statistics.median(times):.3f} s  (min {min(times):.3f}, max {max(times):.3f})"
      f"  peak RSS {max(peaks):.0f} MiB  {out.decode().strip()[:90]}")
PY
done
