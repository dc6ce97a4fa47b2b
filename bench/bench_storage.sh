#!/usr/bin/env bash
# Storage comparison: mvcs vs git (gc --aggressive) vs whole-file zstd -19 per version.
#
# Usage (from the repository root, after building):
#   bench/bench_storage.sh [BUILD_DIR] [DATA_DIR] [DATASET...]
#     BUILD_DIR  holds mvcs and bench_repo_bytes (default build-bench)
#     DATA_DIR   the shared data (default ../shared/data)
#     DATASET    names to run (default all): prusa-i3_x-carriage mendel90_sturdy_x_carriage
#                minetest_game_chest_open minetest_game_door_a boxship
#
# For each data set, the versions (oldest first, by file name) are committed one by one
# as the same path, part.obj, into three stores:
#   mvcs  init; per version: cp; `mvcs add part.obj` (first) / `mvcs commit -a`; then
#         `mvcs gc`; measured: `du -sb .mvcs`, plus the stored value bytes that
#         bench_repo_bytes sums through the library (no LMDB page overhead)
#   git   init; per version: cp; git add; git commit; then `git gc --aggressive`;
#         measured: `du -sb .git/objects/pack` and `du -sb .git`
#   zstd  whole-file zstd -19 per version (Git LFS's model): sum of `zstd -19 -c F | wc -c`
# Commits use --allow-empty in both VCSs so that repeated versions still make commits.
# Target (issue 17): mvcs (.mvcs after gc) <= 0.35 x git's pack wherever the pack exceeds 100 KB.
# Timings are wall clock (date +%s.%N) of the whole commit loop and of gc.
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build-bench}" && pwd)
DATA=$(cd "${2:-$ROOT/../shared/data}" && pwd)
shift $(( $# > 2 ? 2 : $# ))
MVCS=$BUILD/mvcs
BYTES=$BUILD/bench_repo_bytes
for tool in "$MVCS" "$BYTES"; do
  [[ -x $tool ]] || { echo "missing $tool (build it first)" >&2; exit 1; }
done
command -v git >/dev/null || { echo "git not found" >&2; exit 1; }
command -v zstd >/dev/null || { echo "zstd not found" >&2; exit 1; }

export MVCS_AUTHOR_NAME=Bench MVCS_AUTHOR_EMAIL=bench@example.com MVCS_AUTHOR_DATE="@1700000000 +0000"
export GIT_AUTHOR_DATE="@1700000000 +0000" GIT_COMMITTER_DATE="@1700000000 +0000"
export GIT_CONFIG_NOSYSTEM=1 GIT_CONFIG_GLOBAL=/dev/null
GIT=(git -c user.name=Bench -c user.email=bench@example.com -c init.defaultBranch=main -c gc.auto=0
     -c core.autocrlf=false)

declare -A DIRS=(
  [prusa-i3_x-carriage]=histories/prusa-i3_x-carriage
  [mendel90_sturdy_x_carriage]=histories/mendel90_sturdy_x_carriage
  [minetest_game_chest_open]=histories/minetest_game_chest_open
  [minetest_game_door_a]=histories/minetest_game_door_a
  [boxship]=workflows/boxship
)
ALL=(prusa-i3_x-carriage mendel90_sturdy_x_carriage minetest_game_chest_open minetest_game_door_a boxship)
SETS=("$@")
(( ${#SETS[@]} )) || SETS=("${ALL[@]}")

now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

WORK=$(mktemp -d "${TMPDIR:-/tmp}/mvcs-bench-storage-XXXXXX")
trap 'rm -rf "$WORK"' EXIT

echo "bench_storage.sh $BUILD $DATA ${SETS[*]}"
echo "date $(date -u +%Y-%m-%dT%H:%M:%SZ), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "mvcs: $("$MVCS" --version); $(git --version); zstd $(zstd -V | grep -o 'v[0-9.]*' | head -1)"
echo

ROWS=()
SPLIT=()
for name in "${SETS[@]}"; do
  src=$DATA/${DIRS[$name]:?unknown data set $name}
  mapfile -t files < <(find "$src" -maxdepth 1 -name '*.obj' -printf '%f\n' | sort)
  n=${#files[@]}
  raw=0 zsum=0
  for f in "${files[@]}"; do
    raw=$(( raw + $(stat -c %s "$src/$f") ))
    zsum=$(( zsum + $(zstd -q -19 -c "$src/$f" | wc -c) ))
  done

  # mvcs
  m=$WORK/$name-mvcs
  mkdir -p "$m"
  (
    cd "$m"
    "$MVCS" init -q
    t0=$(now)
    i=0
    for f in "${files[@]}"; do
      i=$((i + 1))
      cp "$src/$f" part.obj
      if (( i == 1 )); then
        "$MVCS" add part.obj >/dev/null
        "$MVCS" commit -q --allow-empty -m "v$i $f"
      else
        "$MVCS" commit -q -a --allow-empty -m "v$i $f"
      fi
    done
    echo "$(since "$t0")" > "$WORK/commit_s"
    "$BYTES" --total > "$WORK/mvcs_pre_gc"
    t0=$(now)
    "$MVCS" gc -q
    echo "$(since "$t0")" > "$WORK/gc_s"
    "$MVCS" fsck -q || { echo "mvcs fsck FAILED for $name" >&2; exit 1; }
  )
  mvcs_du=$(du -sb "$m/.mvcs" | cut -f1)
  mvcs_objs=$("$BYTES" --total "$m")
  read -r s_snap s_delta s_tree s_commit s_blob s_kf s_total < <("$BYTES" --split "$m")
  data_mdb=$(stat -c %s "$m/.mvcs/data.mdb")
  SPLIT+=("$name|$s_snap|$s_delta|$s_tree|$s_commit|$s_kf|$s_total|$data_mdb|$(( data_mdb - s_total ))|$(( mvcs_du - data_mdb ))")
  mvcs_pre=$(cat "$WORK/mvcs_pre_gc")
  commit_s=$(cat "$WORK/commit_s")
  gc_s=$(cat "$WORK/gc_s")

  # git
  g=$WORK/$name-git
  mkdir -p "$g"
  (
    cd "$g"
    "${GIT[@]}" init -q
    t0=$(now)
    i=0
    for f in "${files[@]}"; do
      i=$((i + 1))
      cp "$src/$f" part.obj
      "${GIT[@]}" add part.obj
      "${GIT[@]}" commit -q --allow-empty -m "v$i $f"
    done
    echo "$(since "$t0")" > "$WORK/git_commit_s"
    t0=$(now)
    "${GIT[@]}" gc --aggressive -q
    echo "$(since "$t0")" > "$WORK/git_gc_s"
    "${GIT[@]}" rev-list --count HEAD > "$WORK/git_count"
  )
  git_pack=$(du -sb "$g/.git/objects/pack" | cut -f1)
  git_all=$(du -sb "$g/.git" | cut -f1)
  git_s="$(cat "$WORK/git_commit_s")+$(cat "$WORK/git_gc_s")"
  git_count=$(cat "$WORK/git_count")

  ratio=$(awk -v a="$mvcs_du" -v b="$git_pack" 'BEGIN { printf "%.3f", a / b }')
  if (( git_pack > 100 * 1024 )); then
    target=$(awk -v a="$mvcs_du" -v b="$git_pack" 'BEGIN { print (a <= 0.35 * b) ? "OK" : "MISSED" }')
  else
    target="n/a (pack<=100KB)"
  fi
  printf '%s: %d versions (git commits %s), mvcs commits %.2f s + gc %.2f s; stored values %s -> %s B after gc; git %s s\n' \
    "$name" "$n" "$git_count" "$commit_s" "$gc_s" "$mvcs_pre" "$mvcs_objs" "$git_s"
  ROWS+=("$name|$n|$raw|$mvcs_du|$mvcs_objs|$git_pack|$git_all|$zsum|$ratio|$target|$commit_s+$gc_s")
  rm -rf "$m" "$g"
done

echo
fmt='%-27s %5s %10s %10s %10s %10s %10s %10s %8s  %-18s %s\n'
printf "$fmt" dataset vers raw_B mvcs_B mvcs_obj_B git_pack_B git_dir_B zstd19_B mvcs/pk target mvcs_s
for r in "${ROWS[@]}"; do
  IFS='|' read -r a b c d e f g h i j k <<< "$r"
  printf "$fmt" "$a" "$b" "$c" "$d" "$e" "$f" "$g" "$h" "$i" "$j" "$k"
done
echo
echo "Where mvcs's bytes go after gc (stored value bytes by object type; LMDB = data.mdb - values;"
echo "other = lock.mdb, config, directory entries):"
fmt2='%-27s %10s %10s %8s %8s %6s %10s %10s %10s %8s\n'
printf "$fmt2" dataset snapshots deltas trees commits kf_tbl values data.mdb LMDB_ovh other
for r in "${SPLIT[@]}"; do
  IFS='|' read -r a b c d e f g h i j <<< "$r"
  printf "$fmt2" "$a" "$b" "$c" "$d" "$e" "$f" "$g" "$h" "$i" "$j"
done
echo
echo "mvcs_B: du -sb .mvcs after mvcs gc; mvcs_obj_B: stored value bytes (Objects + Packs + Keyframes) after gc;"
echo "git_pack_B: du -sb .git/objects/pack after git gc --aggressive; git_dir_B: du -sb .git;"
echo "zstd19_B: sum over versions of zstd -19 -c FILE | wc -c; mvcs/pk: mvcs_B / git_pack_B;"
echo "target: mvcs_B <= 0.35 x git_pack_B where git_pack_B > 100 KB; mvcs_s: commit loop + gc, seconds."
