# Tracking, commit after a bmesh edit, commit on save, and mvcs's errors as reports.
import os
import sys

import bmesh
import bpy

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402


def edit_with_bmesh(obj):
    """Moves some vertices, extrudes a face and dissolves three quads into one n-gon."""
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    bm.verts.ensure_lookup_table()
    bm.faces.ensure_lookup_table()
    for v in bm.verts[:30]:
        v.co.z += 0.25
    res = bmesh.ops.extrude_face_region(bm, geom=[bm.faces[100]])
    bmesh.ops.translate(bm, verts=[e for e in res["geom"] if isinstance(e, bmesh.types.BMVert)],
                        vec=(0.0, 0.0, 0.4))
    bm.faces.ensure_lookup_table()
    f = bm.faces[200]
    ring = [f] + [g for e in f.edges for g in e.link_faces if g is not f][:2]
    bmesh.ops.dissolve_faces(bm, faces=ring)
    bm.to_mesh(obj.data)
    bm.free()
    obj.data.update()


def test_commit(env):
    obj = harness.tracked_mesh(env, "c3d_suzanne.obj", "models/suzanne.obj", "Suzanne as imported")
    assert obj["mvcs_path"] == "models/suzanne.obj"
    harness.assert_same(harness.parse_obj(env.mvcs("show", "HEAD:models/suzanne.obj")), obj, "first commit")

    # A modifier is not applied: the committed mesh stays the object's own.
    obj.modifiers.new("subsurf", "SUBSURF")
    edit_with_bmesh(obj)
    faces_in_blender = len(obj.data.polygons)
    assert max(len(p.vertices) for p in obj.data.polygons) > 4, "the edit made no n-gon"
    bpy.ops.mvcs.refresh()
    assert bpy.context.scene.mvcs.changed == "models/suzanne.obj", bpy.context.scene.mvcs.changed
    bpy.ops.mvcs.commit(message="Moved, extruded, dissolved")
    committed = harness.parse_obj(env.mvcs("show", "HEAD:models/suzanne.obj"))
    harness.assert_same(committed, obj, "after the bmesh edit")
    assert len(committed[1]) == faces_in_blender
    assert max(len(f) for f in committed[1]) > 4, "the n-gon was not kept"
    assert bpy.context.scene.mvcs.changed == "", bpy.context.scene.mvcs.changed
    assert bpy.context.scene.mvcs.branch == "main"
    log = env.json("log", "--json")
    assert [c["message"] for c in log] == ["Moved, extruded, dissolved\n", "Suzanne as imported\n"], log
    assert len(bpy.context.scene.mvcs.log) == 2
    assert bpy.context.scene.mvcs.log[0].date.endswith(" +0000"), bpy.context.scene.mvcs.log[0].date

    # UVs are kept, and a change of UVs alone is a change to commit.
    obj.data.uv_layers.new(name="UVMap")
    bpy.ops.mvcs.commit(message="UV map")
    assert env.mvcs("show", "HEAD:models/suzanne.obj").count(b"\nvt ") > 0
    obj.data.uv_layers.active.data[7].uv = (0.125, 0.75)
    bpy.ops.mvcs.commit(message="One UV moved")
    diff = env.json("diff", "--json", "HEAD~1", "HEAD", ok=(1,))["files"][0]
    assert diff["faces_added"] == [] and len(diff["faces_attributes_changed"]) == 1, diff["faces_attributes_changed"]
    harness.assert_same(harness.parse_obj(env.mvcs("show", "HEAD:models/suzanne.obj")), obj, "after the UV edit")

    # The committed file opened as a new tracked object is the same mesh.
    bpy.ops.mvcs.open_file(path="models/suzanne.obj")
    opened = bpy.context.active_object
    assert opened is not obj and opened["mvcs_path"] == "models/suzanne.obj"
    assert harness.blender_mesh(opened) == harness.blender_mesh(obj)
    bpy.data.objects.remove(opened)
    bpy.context.view_layer.objects.active = obj

    # Nothing changed: no empty commit.
    bpy.ops.mvcs.commit(message="again")
    assert len(env.json("log", "--json")) == 4

    # Commit on save.
    bpy.context.preferences.addons["mvcs_blender"].preferences.commit_on_save = True
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    bm.verts.ensure_lookup_table()
    bm.verts[5].co.x -= 0.5
    bm.to_mesh(obj.data)
    bm.free()
    blend = os.path.join(env.work, "scene.blend")
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    log = env.json("log", "--json")
    assert log[0]["message"] == "Save scene.blend\n", log[0]["message"]
    harness.assert_same(harness.parse_obj(env.mvcs("show", "HEAD:models/suzanne.obj")), obj, "commit on save")
    bpy.ops.wm.save_as_mainfile(filepath=blend)  # unchanged: no commit
    assert len(env.json("log", "--json")) == 5

    # mvcs's failures are reports (bpy turns an ERROR report into RuntimeError), not tracebacks.
    try:
        bpy.ops.mvcs.switch_branch(branch="no-such-branch")
        raise AssertionError("switching to a missing branch did not fail")
    except RuntimeError as e:
        assert "mvcs switch" in str(e) and "no-such-branch" in str(e), str(e)
    bpy.context.preferences.addons["mvcs_blender"].preferences.mvcs_binary = "/nonexistent/mvcs"
    try:
        bpy.ops.mvcs.commit(message="x")
        raise AssertionError("a missing binary did not fail")
    except RuntimeError as e:
        assert "mvcs binary not found at '/nonexistent/mvcs'" in str(e), str(e)
    assert len(env.json("log", "--json")) == 5


harness.run(test_commit)
