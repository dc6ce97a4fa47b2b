#!/usr/bin/env bash
# Scored sweep of `mvcs diff --no-index --json` on whole-mesh and per-part motions (issue 15),
# against the known answers of bench/edit_pair_transform.py.
#   bench/bench_align_quality.sh MVCS SHARED [SEEDS] [MESHES...]
# A mesh is a name in SHARED/data/meshes, or a path relative to SHARED/data, or an absolute path.
# Without MESHES: bench_diff_quality.sh's meshes and a few multi-part meshes from the histories.
# Prints one line per case (the scorer's rates; faces called added+deleted; sym_acc, the vertex
# accuracy that takes any correspondence the recorded transform carries onto b's vertex, within
# 1e-6 of b's bbox diagonal, as right; seconds), the skipped cases (a kind that does not apply to
# the mesh), and per kind: vertex_acc (for symmetric_ok kinds the symmetric-aware one), spurious,
# faces added+deleted and seconds.
set -euo pipefail
mvcs=$1; shared=$2; seeds=${3:-1}; shift 3 || shift $#
here=$(cd "$(dirname "$0")" && pwd)
meshes=("$@")
if [ ${#meshes[@]} -eq 0 ]; then
  meshes=(c3d_beast.obj c3d_beetle.obj c3d_fandisk.obj c3d_homer.off c3d_horse.ply c3d_spot.obj
          c3d_stanford-bunny.obj c3d_suzanne.obj c3d_teapot.obj derived_ogre_subdiv1.obj igl_cube_40k.obj
          igl_cylinder.obj igl_horse_quad.obj c3d_nefertiti.obj c3d_igea.ply
          histories/prusa-i3_x-carriage/0012.obj histories/minetest_game_chest_open/0001.obj)
fi
kinds=(units axis-swap axis-reflect rotate-scale similarity+edit part-rigid bend twist inflate pose heavy-sculpt)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
results=$work/results.jsonl skipped=$work/skipped.txt
: >"$skipped"
mesh_path() {
  case $1 in /*) echo "$1" ;; */*) echo "$shared/data/$1" ;; *) echo "$shared/data/meshes/$1" ;; esac
}
for m in "${meshes[@]}"; do
  for k in "${kinds[@]}"; do
    for s in $(seq 1 "$seeds"); do
      d=$work/case
      rm -rf "$d"
      rc=0
      /usr/bin/python3 "$here/edit_pair_transform.py" "$(mesh_path "$m")" "$d" "$k" "$s" --shared "$shared" \
        >"$work/gen.txt" || rc=$?
      if [ $rc -eq 3 ]; then
        echo "skipped: $k $m seed $s: $(cat "$work/gen.txt")" | tee -a "$skipped"
        continue
      elif [ $rc -ne 0 ]; then
        echo "bench_align_quality.sh: edit_pair_transform.py failed on $m $k $s" >&2; exit 2
      fi
      t0=$(date +%s.%N)
      "$mvcs" diff --no-index --json "$d/a.obj" "$d/b.obj" >"$d/diff.json" || [ $? -eq 1 ]
      t1=$(date +%s.%N)
      /usr/bin/python3 "$shared/tools/score_diff.py" "$d/diff.json" "$d/truth.json" >"$d/score.json"
      /usr/bin/python3 - "$d" "$m" "$s" "$(echo "$t1 - $t0" | bc)" "$shared/tools" <<'PY' | tee -a "$results"
import json, sys
import numpy as np
d, mesh, seed, secs, tools = sys.argv[1:6]
sys.path.insert(0, tools)
from edit_pair import read_obj
r = json.load(open(d + "/score.json"))
diff, t = json.load(open(d + "/diff.json")), json.load(open(d + "/truth.json"))
r.update(mesh=mesh, seed=int(seed), seconds=round(float(secs), 3),
         faces_changed=len(diff["faces_added"]) + len(diff["faces_deleted"]),
         symmetric_ok=bool(t.get("symmetric_ok")))
if t.get("transform") or t.get("part_transforms"):
    Va, Vb = read_obj(d + "/a.obj")[0], read_obj(d + "/b.obj")[0]
    vmap = np.array(t["vertex_map"])
    if t.get("transform"):
        M = np.broadcast_to(np.array(t["transform"]), (len(Va), 4, 4))
    else:
        Ms, part = np.array(t["part_transforms"]), np.array(t["part_of_a"])
        M = np.where((part >= 0)[:, None, None], Ms[np.maximum(part, 0)], np.eye(4))
    TA = np.einsum("vij,vj->vi", M[:, :3, :3], Va) + M[:, :3, 3]
    tol = 1e-6 * np.linalg.norm(Vb.max(0) - Vb.min(0))
    partner = np.full(len(Vb), -1)
    for a, b in diff["vertex_matches"]:
        partner[b] = a
    recorded = np.where(vmap < 0, partner < 0, partner == vmap)
    lands = (vmap >= 0) & (partner >= 0)
    lands[lands] = np.linalg.norm(TA[partner[lands]] - Vb[lands], axis=1) <= tol
    r["sym_acc"] = round(float(np.mean(recorded | lands)), 4)
    # fit_acc: also right where the diff's own pairs, per part of a (the whole mesh for a
    # whole-mesh transform), are one similarity (reflection allowed): a self-symmetry of a part,
    # such as a box's, makes the recorded map one of several right answers
    group = np.zeros(len(Va), int) if t.get("transform") else part
    fits = np.zeros(len(Vb), bool)
    pairs = np.array([(a, b) for a, b in diff["vertex_matches"] if vmap[b] >= 0], int).reshape(-1, 2)
    for g in np.unique(group[pairs[:, 0]]) if len(pairs) else []:
        a, b = pairs[group[pairs[:, 0]] == g].T
        X, Y = Va[a] - Va[a].mean(0), Vb[b] - Vb[b].mean(0)
        U, S, Wt = np.linalg.svd(X.T @ Y)
        R = Wt.T @ U.T
        scale = S.sum() / max((X ** 2).sum(), 1e-300)
        fits[b] = np.linalg.norm(scale * X @ R.T - Y, axis=1) <= tol
    r["fit_acc"] = round(float(np.mean(recorded | lands | fits)), 4)
print(json.dumps(r))
PY
    done
  done
done
/usr/bin/python3 - "$results" "$skipped" <<'PY'
import json, sys, collections, statistics
rows = [json.loads(l) for l in open(sys.argv[1])]
by = collections.defaultdict(list)
for r in rows: by[r["kind"]].append(r)
print("\nkind               n  vertex_acc(mean/min)  raw_acc(mean)  fit_acc(mean/min)  spurious(max)  faces+-(max)  seconds(median/max)")
for k, rs in by.items():
    acc = [r["sym_acc"] if r["symmetric_ok"] else r["vertex_acc"] for r in rs]
    sec = [r["seconds"] for r in rs]
    fa = [r["fit_acc"] for r in rs if "fit_acc" in r]
    fit = f"{sum(fa) / len(fa):.4f}/{min(fa):.4f}" if fa else "     -       "
    print(f"{k:16s} {len(rs):3d}   {sum(acc) / len(acc):.4f}/{min(acc):.4f}"
          f"        {sum(r['vertex_acc'] for r in rs) / len(rs):.4f}         {fit}      {max(r['spurious'] for r in rs):.4f}"
          f"   {max(r['faces_changed'] for r in rs):10d}      {statistics.median(sec):.3f}/{max(sec):.3f}")
print("(vertex_acc is symmetric-aware for the symmetric_ok kinds; raw_acc is against the recorded map;\n"
      " fit_acc also takes pairs that one similarity per part carries onto b as right)")
skipped = open(sys.argv[2]).read().splitlines()
print(f"skipped: {len(skipped)}" + "".join("\n  " + s.split(": ", 1)[1] for s in skipped))
PY
