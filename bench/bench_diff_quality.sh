#!/usr/bin/env bash
# Scored sweep of `mvcs diff --no-index --json` against edit_pair.py's known answers.
#   bench/bench_diff_quality.sh MVCS SHARED [SEEDS] [MESHES...]
# Prints one line per case (kind, mesh, seed, the scorer's rates, seconds) and per-kind
# means and minimums at the end.
set -euo pipefail
mvcs=$1; shared=$2; seeds=${3:-1}; shift 3 || shift $#
meshes=("$@")
if [ ${#meshes[@]} -eq 0 ]; then
  meshes=(c3d_beast.obj c3d_beetle.obj c3d_fandisk.obj c3d_homer.off c3d_horse.ply c3d_spot.obj
          c3d_stanford-bunny.obj c3d_suzanne.obj c3d_teapot.obj derived_ogre_subdiv1.obj igl_cube_40k.obj
          igl_cylinder.obj igl_horse_quad.obj c3d_nefertiti.obj c3d_igea.ply)
fi
kinds=(shuffle sculpt delete poke extrude sculpt+delete)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
results=$work/results.jsonl
for m in "${meshes[@]}"; do
  for k in "${kinds[@]}"; do
    for s in $(seq 1 "$seeds"); do
      d=$work/case
      rm -rf "$d"
      /usr/bin/python3 "$shared/tools/edit_pair.py" "$shared/data/meshes/$m" "$d" "$k" "$s" >/dev/null
      t0=$(date +%s.%N)
      "$mvcs" diff --no-index --json "$d/a.obj" "$d/b.obj" >"$d/diff.json" || [ $? -eq 1 ]
      t1=$(date +%s.%N)
      score=$(python3 "$shared/tools/score_diff.py" "$d/diff.json" "$d/truth.json")
      changed=$(python3 -c "import json;d=json.load(open('$d/diff.json'));print(int(bool(d['faces_added'] or d['faces_deleted'] or d['vertices_moved'] or d['vertices_added'] or d['vertices_deleted'])))")
      echo "$score" | python3 -c "import json,sys;r=json.load(sys.stdin);r.update(mesh='$m',seed=$s,seconds=round($t1-$t0,3),changed=$changed);print(json.dumps(r))" | tee -a "$results"
    done
  done
done
python3 - "$results" <<'PY'
import json, sys, collections
rows = [json.loads(l) for l in open(sys.argv[1])]
by = collections.defaultdict(list)
for r in rows: by[r["kind"]].append(r)
print("\nkind            n  vertex_acc(mean/min)  spurious(max)  missed(max)  moved_recall(min)  face_acc(min)")
for k, rs in by.items():
    m = lambda f: sum(r[f] for r in rs) / len(rs)
    print(f"{k:14s} {len(rs):3d}   {m('vertex_acc'):.4f}/{min(r['vertex_acc'] for r in rs):.4f}"
          f"        {max(r['spurious'] for r in rs):.4f}        {max(r['missed'] for r in rs):.4f}"
          f"       {min(r['moved_recall'] for r in rs):.4f}           {min(r['face_acc'] for r in rs):.4f}")
sh = [r for r in rows if r["kind"] == "shuffle"]
print("shuffle reported as changed:", sum(r["changed"] for r in sh), "of", len(sh))
PY
