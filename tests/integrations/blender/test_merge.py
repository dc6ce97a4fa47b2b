# Branches and a merge with mesh conflicts: switch (the mesh reloads), merge, the
# conflict regions of both sides as objects, Keep ours / Keep theirs, finish the merge.
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

PATH = "suzanne.obj"


def move_first(obj, n, dx):
    """Moves Suzanne's first n vertices (both eyebrows: the file alternates sides) by dx."""
    for v in obj.data.vertices[:n]:
        v.co.x += dx
    obj.data.update()


def test_merge(env):
    obj = harness.tracked_mesh(env, "c3d_suzanne.obj", PATH, "base")
    base = harness.blender_mesh(obj)
    st = bpy.context.scene.mvcs

    # Their branch moves the brows left, ours right: two conflicts, one per brow.
    bpy.ops.mvcs.switch_branch(branch="theirs", create=True)
    assert st.branch == "theirs"
    move_first(obj, 20, -0.3)
    bpy.ops.mvcs.commit(message="theirs: brows left")
    theirs = harness.blender_mesh(obj)
    bpy.ops.mvcs.switch_branch(branch="main")
    assert st.branch == "main"
    assert harness.blender_mesh(obj) == base, "switching back did not load main's mesh"
    # Uncommitted changes in Blender stop a switch.
    move_first(obj, 20, 0.3)
    try:
        bpy.ops.mvcs.switch_branch(branch="theirs")
        raise AssertionError("switched over uncommitted changes")
    except RuntimeError as e:
        assert "uncommitted changes in Blender (suzanne.obj)" in str(e), str(e)
    bpy.ops.mvcs.commit(message="ours: brows right")
    ours = harness.blender_mesh(obj)

    bpy.ops.mvcs.merge(branch="theirs")
    status = env.json("status", "--json")
    unmerged = status["merge"]["unmerged"]
    assert [u["path"] for u in unmerged] == [PATH]
    conflicts = unmerged[0]["conflicts"]
    assert len(conflicts) == 2, conflicts
    assert st.merging and len(st.conflicts) == 2
    for c in conflicts:
        for side in ("ours", "theirs"):
            o = bpy.data.objects["%s conflict %d %s" % (PATH, c["number"], side)]
            assert len(o.data.polygons) == c[side + "_faces"], (o.name, len(o.data.polygons), c)
    # The tracked object holds the faces outside the conflicts.
    work = open(os.path.join(env.repo, PATH), "rb").read()
    in_groups, group = 0, ""
    for line in work.decode().splitlines():
        if line.startswith("g "):
            group = line[2:].strip()
        elif line.startswith("f ") and group.startswith("mvcs-conflict-"):
            in_groups += 1
    assert in_groups == sum(c["ours_faces"] + c["theirs_faces"] for c in conflicts), in_groups
    assert len(obj.data.polygons) == len(harness.parse_obj(work)[1]) - in_groups
    # Committing is refused while conflicts are open.
    try:
        bpy.ops.mvcs.commit(message="too early")
        raise AssertionError("committed during a merge")
    except RuntimeError as e:
        assert "a merge is in progress" in str(e), str(e)

    bpy.ops.mvcs.keep(path=PATH, number=1, side="ours")
    assert env.json("status", "--json")["merge"]["unmerged"][0]["conflicts"][0]["choice"] == "ours"
    assert "%s conflict 1 ours" % PATH not in bpy.data.objects
    assert "%s conflict 2 theirs" % PATH in bpy.data.objects
    bpy.ops.mvcs.keep(path=PATH, number=2, side="theirs")
    assert not any(o.get("mvcs_conflict_of") for o in bpy.data.objects), "conflict objects left"
    harness.assert_same(harness.parse_obj(open(os.path.join(env.repo, PATH), "rb").read()), obj, "resolved")
    bpy.ops.mvcs.merge_continue()
    head = env.json("log", "--json", "-n", "1")[0]
    assert len(head["parents"]) == 2, head
    assert not st.merging and len(st.conflicts) == 0
    merged = harness.parse_obj(env.mvcs("show", "HEAD:" + PATH))
    harness.assert_same(merged, obj, "merge commit")
    # Conflict 1 (ours) and conflict 2 (theirs): each moved vertex comes from one side.
    pos = {harness.f32(p) for p in merged[0]}
    from_ours = sum(1 for p in ours[0][:20] if p in pos)
    from_theirs = sum(1 for p in theirs[0][:20] if p in pos)
    assert from_ours > 0 and from_theirs > 0 and from_ours + from_theirs == 20, (from_ours, from_theirs)

    # A branch that only moved the chin merges by fast-forward; the mesh follows.
    bpy.ops.mvcs.switch_branch(branch="chin", create=True)
    for v in obj.data.vertices[-10:]:
        v.co.z -= 0.2
    obj.data.update()
    bpy.ops.mvcs.commit(message="chin down")
    chin = harness.blender_mesh(obj)
    bpy.ops.mvcs.switch_branch(branch="main")
    assert harness.blender_mesh(obj) != chin
    bpy.ops.mvcs.merge(branch="chin")
    assert not st.merging and harness.blender_mesh(obj) == chin
    assert env.json("status", "--json")["branch"] == "main"

    # A conflicted merge aborted: the mesh, the branch and the conflict objects as before.
    bpy.ops.mvcs.switch_branch(branch="again", create=True)
    move_first(obj, 20, -0.2)
    bpy.ops.mvcs.commit(message="again: brows left")
    bpy.ops.mvcs.switch_branch(branch="main")
    move_first(obj, 20, 0.2)
    bpy.ops.mvcs.commit(message="main: brows right")
    before = harness.blender_mesh(obj)
    head = env.json("log", "--json", "-n", "1")[0]["id"]
    bpy.ops.mvcs.merge(branch="again")
    assert st.merging and any(o.get("mvcs_conflict_of") for o in bpy.data.objects)
    bpy.ops.mvcs.merge_abort()
    assert not st.merging and env.json("status", "--json")["merge"] is None
    assert not any(o.get("mvcs_conflict_of") for o in bpy.data.objects), "conflict objects left after abort"
    assert harness.blender_mesh(obj) == before
    assert env.json("log", "--json", "-n", "1")[0]["id"] == head


harness.run(test_merge)
