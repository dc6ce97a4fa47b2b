#!/usr/bin/env bash
# Speed of `mvcs merge-file` on c3d_nefertiti.obj (100k faces) against the two diffs it
# implies (`mvcs diff --no-index BASE OURS` + `BASE THEIRS`), median of RUNS runs each,
# end to end (parse, match, write). The issue's target: merge <= 2x the two diffs.
# Then `mvcs merge other` in a repository holding the three versions (read from the
# store, merge, store the result, write the work file, commit), undone between runs.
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
import os, tempfile
repo = tempfile.mkdtemp(dir=os.path.dirname(d))
env = dict(os.environ, MVCS_AUTHOR_NAME="bench", MVCS_AUTHOR_EMAIL="bench@example.com")
def run(*args):
    subprocess.run([mvcs, *args], cwd=repo, env=env, check=True, stdout=subprocess.DEVNULL)
def put(name):
    with open(f"{d}/{name}.obj", "rb") as src, open(f"{repo}/head.obj", "wb") as dst:
        dst.write(src.read())
run("init", "-q"); put("base"); run("add", "head.obj"); run("commit", "-q", "-m", "base")
run("branch", "other"); put("ours"); run("commit", "-q", "-a", "-m", "ours")
run("switch", "-q", "other"); put("theirs"); run("commit", "-q", "-a", "-m", "theirs"); run("switch", "-q", "main")
repo_merge = []
for _ in range(runs):
    t0 = time.perf_counter()
    p = subprocess.run([mvcs, "merge", "-q", "other"], cwd=repo, env=env)
    repo_merge.append(time.perf_counter() - t0)
    if p.returncode != 0: sys.exit(f"mvcs merge exited {p.returncode}")
    run("reset", "-q", "--hard", "HEAD~1")
rm = statistics.median(repo_merge)
print(f"nefertiti {e1}/{e2}: mvcs merge (repository, commits) median {rm:.3f} s, ratio to two diffs {rm / dd:.2f}")
PY
/usr/bin/python3 "$shared/tools/mesh_equal.py" "$work/c/out.obj" "$work/c/expected.obj"
