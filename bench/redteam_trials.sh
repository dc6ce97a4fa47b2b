#!/usr/bin/env bash
# The many-trial versions of the red-team regression tests (issue 14), too slow for ctest:
#   map     LMDB map growth under concurrent writers (the LmdbGrowth gtests, repeated)
#   stash   `mvcs stash` of the 496k-face mesh killed (SIGKILL) at a random system call
#   damage  a store with random damage (a flipped bit, a zeroed page, a cut): no command
#           may crash, fsck must answer
#   switch  a switch of several big meshes killed at a random system call, then re-run
#
# Usage (from the repository root, after building mvcs and mvcs_tests):
#   bench/redteam_trials.sh [BUILD_DIR] [TRIALS] [FAMILY...]
#     BUILD_DIR  default build; TRIALS per family, default 50; FAMILY default all
# Prints one line per family: trials, failures. Exit 1 when any trial failed.
set -uo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=$(cd "${1:-$ROOT/build}" && pwd)
TRIALS=${2:-50}
shift $(( $# > 2 ? 2 : $# ))
FAMILIES=${*:-map stash damage switch}
MVCS=$BUILD/mvcs
DATA=$ROOT/../shared/data
EQUAL="python3 $ROOT/../shared/tools/mesh_equal.py"
export MVCS_AUTHOR_NAME=Trial MVCS_AUTHOR_EMAIL=trial@example.com MVCS_AUTHOR_DATE="@1700000000 +0000"
export HOME=$(mktemp -d)
WORK=$(mktemp -d)
trap 'rm -rf "$WORK" "$HOME"' EXIT
failed_any=0

report() {  # family trials failures
  echo "$1: $2 trials, $3 failed"
  [ "$3" -eq 0 ] || failed_any=1
}

run_map() {
  local out
  out=$("$BUILD/mvcs_tests" --gtest_filter='LmdbGrowth.*' --gtest_repeat="$TRIALS" 2>&1)
  report map "$TRIALS" "$(grep -c '^\[  FAILED  \]' <<<"$out" || true)"
}

run_stash() {
  local fails=0 t
  for t in $(seq "$TRIALS"); do
    local d=$WORK/stash$t
    mkdir -p "$d" && cd "$d"
    "$MVCS" init -q && cp "$DATA/meshes/derived_ogre_subdiv1.obj" ship.obj && echo notes > notes.txt
    "$MVCS" add . && "$MVCS" commit -q -m base
    cp "$DATA/meshes/c3d_beast.obj" ship.obj && echo "uncommitted $t" > notes.txt
    local calls=(pwrite64 fdatasync fsync rename openat write)
    local sys=${calls[RANDOM % ${#calls[@]}]} when=$((RANDOM % 12 + 1))
    { strace -f -qq -o /dev/null -e "inject=$sys:signal=KILL:when=$when" "$MVCS" stash >/dev/null 2>&1; } 2>/dev/null
    if cmp -s notes.txt <(echo "uncommitted $t") && $EQUAL "$DATA/meshes/c3d_beast.obj" ship.obj >/dev/null 2>&1; then
      :  # untouched
    elif [ "$("$MVCS" stash list | wc -l)" -eq 1 ] && "$MVCS" reset -q --hard && "$MVCS" stash pop >/dev/null &&
         cmp -s notes.txt <(echo "uncommitted $t") && $EQUAL "$DATA/meshes/c3d_beast.obj" ship.obj >/dev/null 2>&1; then
      :  # saved in the stash and brought back
    else
      echo "stash: LOST at $sys #$when (trial $t)"; fails=$((fails + 1))
    fi
    "$MVCS" fsck -q || { echo "stash: fsck failed at $sys #$when"; fails=$((fails + 1)); }
    cd "$WORK" && rm -rf "$d"
  done
  report stash "$TRIALS" "$fails"
}

run_damage() {
  local fails=0 t base=$WORK/damage-base
  mkdir -p "$base" && cd "$base"
  "$MVCS" init -q
  for i in $(seq 0 9); do cp "$DATA/workflows/boxship/$(printf %04d $((10 + 3 * i))).obj" "m$i.obj"; done
  "$MVCS" add . && "$MVCS" commit -q -m base
  for r in $(seq 30); do echo "$r" > "n$r.txt"; "$MVCS" add . && "$MVCS" commit -q -m "c$r"; done
  local size pages
  size=$(stat -c %s .mvcs/data.mdb); pages=$((size / 4096))
  for t in $(seq "$TRIALS"); do
    local d=$WORK/damage$t kind=$((RANDOM % 3))
    cp -a "$base" "$d" && rm -f "$d/.mvcs/lock.mdb"
    case $kind in
      0) python3 -c "import sys,random; f=open(sys.argv[1],'r+b'); n=random.randrange($size); f.seek(n); b=f.read(1)[0]; f.seek(n); f.write(bytes([b ^ (1 << random.randrange(8))]))" "$d/.mvcs/data.mdb" ;;
      1) dd if=/dev/zero of="$d/.mvcs/data.mdb" bs=4096 seek=$((RANDOM % (pages - 2) + 2)) count=1 conv=notrunc 2>/dev/null ;;
      2) truncate -s $((RANDOM * 7 % size)) "$d/.mvcs/data.mdb" ;;
    esac
    cd "$d"
    for cmd in "fsck" "status" "log --oneline" "checkout -q HEAD~3" "gc -q"; do
      $MVCS $cmd >/dev/null 2>&1
      local rc=$?
      if [ $rc -gt 2 ]; then echo "damage: '$cmd' died (rc $rc) after damage kind $kind (trial $t)"; fails=$((fails + 1)); fi
    done
    cd "$WORK" && rm -rf "$d"
  done
  report damage "$TRIALS" "$fails"
}

run_switch() {
  local fails=0 t
  for t in $(seq "$TRIALS"); do
    local d=$WORK/switch$t
    mkdir -p "$d" && cd "$d"
    "$MVCS" init -q && cp "$DATA/meshes/c3d_suzanne.obj" a.obj && "$MVCS" add . && "$MVCS" commit -q -m one
    "$MVCS" switch -q -c feat
    for m in c3d_beast c3d_nefertiti c3d_spot c3d_teapot; do cp "$DATA/meshes/$m.obj" "$m.obj"; done
    "$MVCS" add . && "$MVCS" commit -q -m two
    "$MVCS" switch -q main
    local calls=(fsync rename pwrite64 openat unlink)
    local sys=${calls[RANDOM % ${#calls[@]}]} when=$((RANDOM % 8 + 1))
    { strace -f -qq -o /dev/null -e "inject=$sys:signal=KILL:when=$when" "$MVCS" switch feat >/dev/null 2>&1; } 2>/dev/null
    if ! "$MVCS" switch -q feat || ! "$MVCS" status | grep -q "nothing to commit" || ls | grep -q 'mvcs-tmp'; then
      echo "switch: the re-run did not finish after $sys #$when (trial $t)"; fails=$((fails + 1))
    fi
    cd "$WORK" && rm -rf "$d"
  done
  report switch "$TRIALS" "$fails"
}

for f in $FAMILIES; do "run_$f"; done
exit $failed_any
