#!/usr/bin/env bash
# `mvcs status` against `git status` on one large mesh, in the same run.
#
# Usage (from the repository root, after building):
#   bench/bench_status.sh [BUILD_DIR] [MESH] [RUNS]
#     BUILD_DIR  holds mvcs (default build)
#     MESH       default ../shared/data/meshes/derived_ogre_subdiv1.obj (496,032 faces)
#     RUNS       timed runs per figure (default 11); the median is printed
#
# Both tools get the mesh as part.obj, added and committed; then, median of RUNS each:
#   clean    status right after the commit (the file is as committed; its stat data
#            from before the add vouches for it)
#   touched  status after `touch part.obj` (same bytes, new mtime: mvcs re-hashes, git
#            re-hashes; neither parses)
#   edited   status after one vertex line of part.obj changed (mvcs parses the file and
#            counts the faces its delta against the commit changes; git hashes it)
# Targets (issue 13): clean <= 3x git; edited <= the parse plus delta time of commit.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
MESH=${2:-$ROOT/../shared/data/meshes/derived_ogre_subdiv1.obj}
RUNS=${3:-11}
MVCS=$BUILD/mvcs
[[ -x $MVCS ]] || { echo "missing $MVCS (build it first)" >&2; exit 1; }

export MVCS_AUTHOR_NAME=Bench MVCS_AUTHOR_EMAIL=bench@example.com MVCS_AUTHOR_DATE="@1700000000 +0000"
export GIT_CONFIG_NOSYSTEM=1 GIT_CONFIG_GLOBAL=/dev/null
GIT=(git -c user.name=Bench -c user.email=bench@example.com -c init.defaultBranch=main -c gc.auto=0)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mkdir -p "$work/m" "$work/g"
cp "$MESH" "$work/m/part.obj"; cp "$MESH" "$work/g/part.obj"
(cd "$work/m" && "$MVCS" init -q && "$MVCS" add part.obj && "$MVCS" commit -q -m v1)
(cd "$work/g" && "${GIT[@]}" init -q && "${GIT[@]}" add part.obj && "${GIT[@]}" commit -q -m v1)

# median_ms DIR CMD...: the median wall time of RUNS runs, in ms.
median_ms() {
  local dir=$1; shift
  python3 - "$dir" "$RUNS" "$@" <<'PY'
import statistics, subprocess, sys, time
d, runs, cmd = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
t = []
for _ in range(runs):
    s = time.perf_counter()
    subprocess.run(cmd, cwd=d, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t.append((time.perf_counter() - s) * 1000)
print(f"{statistics.median(t):.1f}")
PY
}

row() {
  local name=$1 m g
  m=$(median_ms "$work/m" "$MVCS" status)
  g=$(median_ms "$work/g" "${GIT[@]}" status)
  printf "%-8s mvcs %8s ms   git %8s ms   ratio %5.2f\n" "$name" "$m" "$g" "$(python3 -c "print($m/$g)")"
}

echo "bench_status: $(basename "$MESH"), $RUNS runs per figure, load $(cut -d' ' -f1-3 /proc/loadavg)"
sleep 0.1
row clean
touch "$work/m/part.obj" "$work/g/part.obj"
row touched
python3 - "$work/m/part.obj" "$work/g/part.obj" <<'PY'
import sys
for p in sys.argv[1:]:
    lines = open(p, 'rb').read().split(b'\n')
    i = next(k for k, l in enumerate(lines) if l.startswith(b'v '))
    f = lines[i].split(b' ')
    f[1] = b'%.6f' % (float(f[1]) + 0.001)
    lines[i] = b' '.join(f)
    open(p, 'wb').write(b'\n'.join(lines))
PY
row edited
