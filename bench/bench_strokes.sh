#!/usr/bin/env bash
# A sculpting session on one dense mesh (issue 17): VERSIONS versions of the 496k-face
# ogre, each one stroke of 200 vertices moved by up to 0.002 (bench/stroke_session.py,
# seeded), committed one by one in mvcs and in git, measured side by side.
#
# Usage (from the repository root, after building):
#   bench/bench_strokes.sh [BUILD_DIR] [VERSIONS] [MESH]
#     BUILD_DIR  holds mvcs (default build)
#     VERSIONS   default 25 (the issue also asks for 100)
#     MESH       default ../shared/data/meshes/derived_ogre_subdiv1.obj
#
# Per version, in each VCS: copy the version over part.obj, then add + commit (the first
# version apart: "first add", the median of it and four more in fresh repositories).
# Then `status` with the next stroke in the work tree, `log --stat`, and `checkout
# HEAD~12 -- part.obj` (then back), each as the median of 5; then `mvcs gc` and
# `git gc --aggressive`, the bytes of .mvcs and .git, and checkouts of the middle and the
# first version (median of 5). git runs with its defaults; mvcs with its own
# verification and fsync. Ratios are mvcs / git.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
VERSIONS=${2:-25}
MESH=${3:-$ROOT/../shared/data/meshes/derived_ogre_subdiv1.obj}
MVCS=$BUILD/mvcs
[[ -x $MVCS ]] || { echo "missing $MVCS (build it first)" >&2; exit 1; }
command -v git > /dev/null || { echo "git not found" >&2; exit 1; }

export MVCS_AUTHOR_NAME=Bench MVCS_AUTHOR_EMAIL=bench@example.com MVCS_AUTHOR_DATE="@1700000000 +0000"
export GIT_AUTHOR_DATE="@1700000000 +0000" GIT_COMMITTER_DATE="@1700000000 +0000"
export GIT_CONFIG_NOSYSTEM=1 GIT_CONFIG_GLOBAL=/dev/null
GIT=(git -c user.name=Bench -c user.email=bench@example.com -c init.defaultBranch=main -c gc.auto=0)

WORK=$(mktemp -d "${TMPDIR:-/tmp}/mvcs-bench-strokes-XXXXXX")
trap 'rm -rf "$WORK"' EXIT
python3 "$ROOT/bench/stroke_session.py" "$MESH" "$WORK/versions" $((VERSIONS + 1))
mkdir "$WORK/mvcs" "$WORK/git"
(cd "$WORK/mvcs" && "$MVCS" init -q)
(cd "$WORK/git" && "${GIT[@]}" init -q)

now() { date +%s.%N; }
# timed DIR CMD...: seconds CMD took in DIR (output discarded).
timed() {
  local dir=$1 t
  shift
  t=$(now)
  (cd "$dir" && "$@" > /dev/null)
  awk -v a="$t" -v b="$(now)" 'BEGIN { printf "%.4f\n", b - a }'
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", (b > 0 ? a / b : 0) }'; }

declare -A FIRST COMMIT STATUS LOG CHECKOUT BYTES OLD
mvcs_commit() { "$MVCS" add part.obj && "$MVCS" commit -q -m "$1"; }
git_commit() { "${GIT[@]}" add part.obj && "${GIT[@]}" commit -q -m "$1"; }
for vcs in mvcs git; do
  dir=$WORK/$vcs
  commits=()
  for ((n = 0; n < VERSIONS; n++)); do
    cp "$WORK/versions/$(printf %04d $n).obj" "$dir/part.obj"
    t=$(timed "$dir" ${vcs}_commit "stroke $n")
    if ((n == 0)); then first=("$t"); else commits+=("$t"); fi
  done
  # The first add is one sample per repository: four more in fresh ones.
  for i in 1 2 3 4; do
    fresh=$WORK/fresh-$vcs
    rm -rf "$fresh" && mkdir "$fresh"
    if [[ $vcs == mvcs ]]; then (cd "$fresh" && "$MVCS" init -q); else (cd "$fresh" && "${GIT[@]}" init -q); fi
    cp "$WORK/versions/0000.obj" "$fresh/part.obj"
    first+=("$(timed "$fresh" ${vcs}_commit "stroke 0")")
  done
  rm -rf "$WORK/fresh-$vcs"
  FIRST[$vcs]=$(printf '%s\n' "${first[@]}" | median)
  COMMIT[$vcs]=$(printf '%s\n' "${commits[@]}" | median)
  cp "$WORK/versions/$(printf %04d "$VERSIONS").obj" "$dir/part.obj"
  if [[ $vcs == mvcs ]]; then st=("$MVCS" status); lg=("$MVCS" log --stat); co=("$MVCS" checkout); else
    st=("${GIT[@]}" status); lg=("${GIT[@]}" log --stat); co=("${GIT[@]}" checkout); fi
  STATUS[$vcs]=$(for i in 1 2 3 4 5; do timed "$dir" "${st[@]}"; done | median)
  LOG[$vcs]=$(for i in 1 2 3 4 5; do timed "$dir" "${lg[@]}"; done | median)
  back=$(( VERSIONS > 12 ? 12 : VERSIONS - 1 ))
  CHECKOUT[$vcs]=$(for i in 1 2 3 4 5; do
    timed "$dir" "${co[@]}" "HEAD~$back" -- part.obj
    (cd "$dir" && "${co[@]}" HEAD -- part.obj > /dev/null)
  done | median)
  if [[ $vcs == mvcs ]]; then (cd "$dir" && "$MVCS" gc -q > /dev/null); BYTES[$vcs]=$(du -sb "$dir/.mvcs" | cut -f1)
  else (cd "$dir" && "${GIT[@]}" gc -q --aggressive); BYTES[$vcs]=$(du -sb "$dir/.git" | cut -f1); fi
  # After gc, every depth of the chain: the middle and the first version.
  for depth in $((VERSIONS / 2)) $((VERSIONS - 1)); do
    OLD[$vcs,$depth]=$(for i in 1 2 3 4 5; do
      timed "$dir" "${co[@]}" "HEAD~$depth" -- part.obj
      (cd "$dir" && "${co[@]}" HEAD -- part.obj > /dev/null)
    done | median)
  done
done

echo "bench_strokes.sh: $VERSIONS versions of $(basename "$MESH"), one 200-vertex stroke each ($(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg))"
printf '%-34s %12s %12s %8s\n' "" mvcs git ratio
row() { printf '%-34s %12s %12s %8s\n' "$1" "$2" "$3" "$(ratio "$2" "$3")"; }
row "storage after gc (bytes)" "${BYTES[mvcs]}" "${BYTES[git]}"
row "first add + commit (s, median)" "${FIRST[mvcs]}" "${FIRST[git]}"
row "add + commit of a stroke (s, median)" "${COMMIT[mvcs]}" "${COMMIT[git]}"
row "status with a stroke (s, median)" "${STATUS[mvcs]}" "${STATUS[git]}"
row "log --stat (s, median)" "${LOG[mvcs]}" "${LOG[git]}"
row "checkout HEAD~$back -- part.obj (s)" "${CHECKOUT[mvcs]}" "${CHECKOUT[git]}"
for depth in $((VERSIONS / 2)) $((VERSIONS - 1)); do
  row "after gc: checkout HEAD~$depth (s)" "${OLD[mvcs,$depth]}" "${OLD[git,$depth]}"
done
