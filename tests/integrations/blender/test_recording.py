# Recording a session: real Blender operators on a cube become steps; stopping commits
# them with mvcs import-sequence, and `mvcs summarize --meshflow` clusters them.
#
# Blender lists only the operators run from its UI in window_manager.operators (what
# the recorder's timer reads while an artist works); operators called from Python are
# not listed, so this script calls recording.note_operator() after each one, as a
# script recording itself would. View operators run on the 3D view of the default
# screen, but headless Blender does not move that view, so the camera stays put.
import os
import random
import sys

import bpy

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

TAGS = {"cam", "vis", "select", "trans", "topo_a", "topo_b", "topo_c", "undo"}


def view3d():
    w = bpy.context.window_manager.windows[0]
    area = [a for a in w.screen.areas if a.type == "VIEW_3D"][0]
    region = [r for r in area.regions if r.type == "WINDOW"][0]
    return dict(window=w, screen=w.screen, area=area, region=region)


def in_view(call):
    """Runs a view3d operator in the default screen's 3D view (transforms and mesh
    operators run without it: Blender 3.4 crashes running them with a region override)."""
    with bpy.context.temp_override(**view3d()):
        call()


def session_ops(rng):
    """A box-modelling session as (idname, call) pairs, in edit mode of the object."""
    o = bpy.ops
    yield "mesh.primitive_cube_add", lambda: o.mesh.primitive_cube_add(size=2)
    yield "mesh.select_mode", lambda: o.mesh.select_mode(type="FACE")
    for i in range(30):
        r = rng.random()
        yield "view3d.view_orbit", lambda: in_view(lambda: o.view3d.view_orbit(angle=0.3, type="ORBITRIGHT"))
        if r < 0.1:
            yield "view3d.zoom", lambda: in_view(lambda: o.view3d.zoom(delta=1))
        yield "mesh.select_random", lambda s=i: o.mesh.select_random(ratio=0.3, seed=s, action="SELECT")
        if r < 0.25:
            yield "mesh.extrude_region_move", lambda: o.mesh.extrude_region_move(
                TRANSFORM_OT_translate={"value": (0.0, 0.0, rng.uniform(0.2, 0.6))})
        elif r < 0.35:
            yield "mesh.inset", lambda: o.mesh.inset(thickness=0.05)
        elif r < 0.45:
            yield "mesh.subdivide", lambda: o.mesh.subdivide()
        elif r < 0.5:
            yield "mesh.merge", lambda: o.mesh.merge(type="CENTER")
        elif r < 0.55:
            yield "mesh.delete", lambda: o.mesh.delete(type="FACE")
            yield "mesh.select_all", lambda: o.mesh.select_all(action="DESELECT")
            yield "mesh.select_mode", lambda: o.mesh.select_mode(type="EDGE")
            yield "mesh.select_non_manifold", lambda: o.mesh.select_non_manifold()
            yield "mesh.edge_face_add", lambda: o.mesh.edge_face_add()
            yield "mesh.select_mode", lambda: o.mesh.select_mode(type="FACE")
        elif r < 0.6:
            yield "mesh.hide", lambda: o.mesh.hide(unselected=False)
            yield "mesh.reveal", lambda: o.mesh.reveal()
        elif r < 0.7:
            yield "transform.resize", lambda: o.transform.resize(value=(1.1, 1.1, 1.1))
        elif r < 0.8:
            yield "transform.rotate", lambda: o.transform.rotate(value=0.2, orient_axis="Z")
        else:
            yield "transform.translate", lambda: o.transform.translate(value=(rng.uniform(-0.2, 0.2), 0.1, 0.0))
        if r < 0.15:
            yield "ed.undo", lambda: o.ed.undo()
        yield "mesh.select_all", lambda: o.mesh.select_all(action="DESELECT")


def test_recording(env):
    bpy.ops.wm.read_factory_settings(use_empty=False)
    env.install_addon()
    from mvcs_blender import recording
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    # The object to record: an empty mesh named ship, tracked as a new file.
    ship = bpy.data.objects.new("ship", bpy.data.meshes.new("ship"))
    bpy.context.scene.collection.objects.link(ship)
    bpy.context.view_layer.objects.active = ship
    ship.select_set(True)
    bpy.ops.mvcs.track(path="ship.obj")
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mvcs.record_start()
    assert bpy.context.scene.mvcs.recording
    rng = random.Random(7)
    for op, call in session_ops(rng):
        try:
            call()
            bpy.ops.ed.undo_push(message=op)
        except RuntimeError:
            continue  # an operator that finds nothing to do (an empty selection) is no step
        recording.note_operator(bpy.context, op)
    steps = list(recording.session().steps)
    print("recorded %d steps, %d tags" % (len(steps), len({s["tag"] for s in steps})), flush=True)
    # An undo may reload the object's data: a Python reference taken before it can dangle.
    ship = bpy.data.objects["ship"]
    bpy.ops.object.mode_set(mode="OBJECT")
    assert len(steps) >= 100, len(steps)
    assert {s["tag"] for s in steps} == TAGS, {s["tag"] for s in steps}
    # Blender's undo really went back: an undo's snapshot is the mesh two steps before it.
    folder = recording.session().dir
    def snap(step):
        return open(os.path.join(folder, step["snapshot"]), "rb").read()
    undone = [i for i, s in enumerate(steps) if s["tag"] == "undo" and i >= 2 and
              steps[i - 1]["snapshot"] != steps[i - 2]["snapshot"] and snap(steps[i]) == snap(steps[i - 2])]
    assert undone, "no undo restored the mesh before the operator it undid"
    changes = sum(1 for a, b in zip([None] + steps, steps) if a is None or a["snapshot"] != b["snapshot"])
    bpy.ops.mvcs.record_stop()
    assert not bpy.context.scene.mvcs.recording

    log = env.json("log", "--json")[::-1]  # oldest first
    ops = [(x["op"], x["tag"], x["selection"]) for c in log for x in c["operations"]]
    assert ops == [(s["op"], s["tag"], s["selection"]) for s in steps], "the commits do not carry the steps"
    mesh_commits = [c for c in log if any(ch["path"] == "ship.obj" for ch in c["changes"])]
    assert len(mesh_commits) <= changes and len(mesh_commits) > 20, (len(mesh_commits), changes)
    harness.assert_same(harness.parse_obj(env.mvcs("show", "HEAD:ship.obj")), ship, "the last step")
    assert env.json("status", "--json")["unstaged"] == []

    flow = env.json("summarize", "ship.obj", "--meshflow", "--json")
    counts = [lv["clusters"] for lv in flow["levels"]]
    assert len(counts) == 11 and counts == sorted(counts, reverse=True), counts
    assert counts[0] > counts[10], counts
    ids = {c["id"] for c in log}
    assert all(set(cl["commits"]) <= ids for cl in flow["clusters"])
    assert counts[0] == len(steps), (counts[0], len(steps))
    # Level 1 on drops undone work: a mesh commit missing from the clusters is an undo.
    covered = {i for cl in flow["clusters"] for i in cl["commits"]}
    missing = [c for c in mesh_commits if c["id"] not in covered]
    assert all([x["tag"] for x in c["operations"]] == ["undo"] for c in missing), missing
    assert len(covered & {c["id"] for c in mesh_commits}) > 10
    assert len(flow["clusters"]) == counts[10]

    # A second session on the committed file goes to a workflow branch of its own.
    head = env.json("log", "--json", "-n", "1")[0]["id"]
    bpy.context.view_layer.objects.active = ship
    bpy.ops.mvcs.record_start()
    bpy.ops.object.mode_set(mode="EDIT")
    for _ in range(3):
        bpy.ops.mesh.select_all(action="SELECT")
        recording.note_operator(bpy.context, "mesh.select_all")
        bpy.ops.transform.translate(value=(0.0, 0.0, 0.1))
        recording.note_operator(bpy.context, "transform.translate")
    bpy.ops.object.mode_set(mode="OBJECT")
    bpy.ops.mvcs.record_stop()
    assert env.json("log", "--json", "-n", "1")[0]["id"] == head, "the second session moved HEAD"
    branches = env.mvcs("branch").decode().split()
    session = [b for b in branches if b.startswith("session-ship-")]
    assert len(session) == 1, branches
    slog = env.json("log", "--json", session[0])
    assert sum(len(c["operations"]) for c in slog) == 6 and len(slog) == 4, [len(c["operations"]) for c in slog]


harness.run(test_recording)
