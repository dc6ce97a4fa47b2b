# History: load an old version (as a new object, and into the mesh), colour the changes
# since a commit (face counts against `mvcs diff --json`), clear them, summarize.
import os
import sys

import bmesh
import bpy

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

PATH = "horse.obj"


def edit(obj):
    """Moves a patch of vertices, extrudes two faces and deletes three."""
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    bm.verts.ensure_lookup_table()
    bm.faces.ensure_lookup_table()
    for v in bm.verts[200:260]:
        v.co.x += 0.01
    faces = [bm.faces[900], bm.faces[1400]]
    res = bmesh.ops.extrude_face_region(bm, geom=faces)
    bmesh.ops.delete(bm, geom=faces, context="FACES")
    bmesh.ops.translate(bm, verts=[e for e in res["geom"] if isinstance(e, bmesh.types.BMVert)],
                        vec=(0.0, 0.02, 0.0))
    bm.faces.ensure_lookup_table()
    bmesh.ops.delete(bm, geom=[bm.faces[i] for i in (10, 11, 12)], context="FACES_ONLY")
    bm.to_mesh(obj.data)
    bm.free()
    obj.data.update()


def colours(obj):
    layer = obj.data.color_attributes["mvcs_changes"]
    out = []
    for p in obj.data.polygons:
        out.append(tuple(round(c, 3) for c in layer.data[p.loop_start].color))
    return out


def test_history(env):
    obj = harness.tracked_mesh(env, "igl_horse_quad.obj", PATH, "v1")
    v1 = harness.blender_mesh(obj)
    edit(obj)
    bpy.ops.mvcs.commit(message="v2")
    v2 = harness.blender_mesh(obj)
    log = env.json("log", "--json")
    id1, id2 = log[1]["id"], log[0]["id"]
    st = bpy.context.scene.mvcs
    assert [e.message for e in st.log] == ["v2", "v1"], [e.message for e in st.log]
    assert st.log[1].commit == id1 and st.log[1].author == "Blender Test"

    # A revision mvcs does not know is an error report naming it, and loads nothing.
    count = len(bpy.data.objects)
    try:
        bpy.ops.mvcs.load_version(revision="no-such-rev")
        raise AssertionError("loading a missing revision did not fail")
    except RuntimeError as e:
        assert "mvcs show" in str(e) and "no-such-rev" in str(e), str(e)
    assert len(bpy.data.objects) == count

    # Load v1 beside the current object, chosen in the history list.
    st.log_index = 1
    bpy.ops.mvcs.load_version(mode="NEW")
    loaded = bpy.data.objects[obj.name + "@" + id1[:8]]
    assert harness.blender_mesh(loaded) == v1, "the loaded version is not v1"
    assert loaded.location.x > obj.location.x, "the old version is not beside the current one"
    assert harness.blender_mesh(obj) == v2, "loading as a new object changed the current one"

    # Colour what changed since v1, and compare with mvcs's own diff of the two commits.
    bpy.context.view_layer.objects.active = obj
    bpy.ops.mvcs.show_changes(revision=id1)
    diff = [f for f in env.json("diff", "--json", id1, id2, ok=(1,))["files"] if f["path"] == PATH][0]
    c = colours(obj)
    from mvcs_blender import diff_colour
    green, orange, grey = diff_colour.ADDED, diff_colour.ATTRIBUTES, diff_colour.GREY
    added = set(diff["faces_added"])
    moved_verts = {ib for _, ib, _ in diff["vertices_moved"]}
    moved_faces = {i for i, f in enumerate(v2[1]) if i not in added and moved_verts & set(f)}
    attr = {b for _, b in diff["faces_attributes_changed"]} - added - moved_faces
    assert len(added) > 0 and len(moved_faces) > 0 and len(diff["faces_deleted"]) > 0, diff.keys()
    assert sum(1 for x in c if x == green) == len(added), (sum(1 for x in c if x == green), len(added))
    assert all(c[i] == green for i in added)
    blue = [i for i, x in enumerate(c) if x not in (green, orange, grey)]
    assert set(blue) == moved_faces, (len(blue), len(moved_faces))
    assert sum(1 for x in c if x == orange) == len(attr)
    overlay = bpy.data.objects[obj.name + " deleted"]
    assert len(overlay.data.polygons) == len(diff["faces_deleted"]), (len(overlay.data.polygons), len(diff["faces_deleted"]))
    assert overlay.display_type == "WIRE"
    old_faces = [[v1[0][v] for v in v1[1][i]] for i in diff["faces_deleted"]]
    ov = harness.blender_mesh(overlay)
    assert [[ov[0][v] for v in f] for f in ov[1]] == old_faces, "the overlay is not v1's deleted faces"
    assert st.diff_summary.startswith("since %s: %d added" % (id1[:8], len(added))), st.diff_summary

    bpy.ops.mvcs.clear_changes()
    assert "mvcs_changes" not in obj.data.color_attributes
    assert obj.name + " deleted" not in bpy.data.objects
    # Showing changes did not touch the work tree or the repository.
    assert env.json("status", "--json")["unstaged"] == []

    # Replace the mesh with v1, commit it: the file is v1 again.
    bpy.ops.mvcs.load_version(revision=id1, mode="REPLACE")
    assert harness.blender_mesh(obj) == v1
    bpy.ops.mvcs.commit(message="back to v1")
    assert env.mvcs("show", "HEAD:" + PATH) == env.mvcs("show", id1 + ":" + PATH)

    # The Steps slider summarizes three commits as two steps, then as three.
    st.summary_level = 2
    want = env.json("summarize", PATH, "--steps", "2", "--json")["levels"][0]["steps"]
    lines = st.summary_text.split("\n")
    assert len(lines) == 2 and lines[0].startswith("step 1: commit"), lines
    for line, step in zip(lines, want):
        assert line.endswith("+%d -%d faces" % (step["faces_added"], step["faces_deleted"])), (line, step)
    st.summary_level = 3
    assert len(st.summary_text.split("\n")) == 3, st.summary_text
    bpy.ops.mvcs.summarize(steps=1)
    one = env.json("summarize", PATH, "--steps", "1", "--json")["levels"][0]["steps"][0]
    assert st.summary_text == "step 1: commits 0,1,2, +%d -%d faces" % (one["faces_added"], one["faces_deleted"]), \
        st.summary_text


harness.run(test_history)
