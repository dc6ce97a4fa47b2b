#!/bin/bash
# Three-way merge quality: ../shared/tools/merge_case.py triples merged by `mvcs merge-file`.
#   apart   must exit 0 and equal expected.obj (mesh_equal.py)
#   same    must exit 0 and equal expected.obj
#   overlap must exit 1 (a conflict, never a silent merge)
# each with and without --seams, over every pair of sculpt/delete/poke and SEEDS seeds.
#
#   bench/bench_merge_quality.sh [BUILD_DIR] [SEEDS] [MESH...]
# Prints one line per failure and the rate per mode and seams setting.
set -u
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
seeds=${2:-2}
shift 2 2>/dev/null
meshes=("$@")
[ ${#meshes[@]} -eq 0 ] && meshes=(c3d_suzanne.obj c3d_spot.obj c3d_beetle.obj c3d_fandisk.obj c3d_teapot.obj)
shared=$here/../shared
py=/usr/bin/python3
mvcs=$build/mvcs
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
edits=(sculpt delete poke)
declare -A pass total
for mesh in "${meshes[@]}"; do
  for seams in "" --seams; do
    for mode in apart same overlap; do
      for e1 in "${edits[@]}"; do
        for e2 in "${edits[@]}"; do
          [ "$mode" = same ] && [ "$e1" != "$e2" ] && continue
          for ((seed = 1; seed <= seeds; seed++)); do
            d=$tmp/case
            rm -rf "$d"
            flag=""
            [ "$mode" = same ] && flag=--same
            [ "$mode" = overlap ] && flag=--overlap
            $py "$shared/tools/merge_case.py" "$shared/data/meshes/$mesh" "$d" "$e1" "$e2" "$seed" $flag $seams >/dev/null || {
              echo "merge_case failed: $mesh $e1 $e2 $seed $flag $seams"
              continue
            }
            "$mvcs" merge-file -q "$d/base.obj" "$d/ours.obj" "$d/theirs.obj" -o "$d/out.obj" >"$d/log" 2>&1
            rc=$?
            ok=0
            if [ "$mode" = overlap ]; then
              [ $rc -eq 1 ] && ok=1
            else
              [ $rc -eq 0 ] && $py "$shared/tools/mesh_equal.py" "$d/out.obj" "$d/expected.obj" >/dev/null && ok=1
            fi
            key="$mode${seams:+ seams}"
            total[$key]=$((${total[$key]:-0} + 1))
            if [ $ok -eq 1 ]; then
              pass[$key]=$((${pass[$key]:-0} + 1))
            else
              echo "FAIL $key: $mesh $e1 $e2 seed $seed (exit $rc) $(head -c 300 "$d/log" | tr '\n' ' ')"
            fi
          done
        done
      done
    done
  done
done
echo "merge quality over: ${meshes[*]} (seeds 1..$seeds)"
for key in apart "apart seams" same "same seams" overlap "overlap seams"; do
  t=${total[$key]:-0}
  p=${pass[$key]:-0}
  [ "$t" -gt 0 ] && printf "  %-14s %4d / %4d  %6.1f%%\n" "$key" "$p" "$t" "$(echo "100 * $p / $t" | bc -l)"
done
