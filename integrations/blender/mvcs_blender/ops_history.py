# History of the active object's file: load a version, colour the changes since one.
import os
import tempfile

import bpy

from . import diff_colour, obj_io, tracking
from .mvcs_cli import MvcsError
from .reporting import reports_errors


def chosen_revision(context, revision):
    """The operator's revision, else the entry selected in the panel's history list."""
    if revision:
        return revision
    st = context.scene.mvcs
    if 0 <= st.log_index < len(st.log):
        return st.log[st.log_index].commit
    raise MvcsError("choose a commit in the history list first (Refresh loads it)")


def tracked_active(context):
    obj = context.active_object
    if obj is None or not tracking.tracked_path(obj):
        raise MvcsError("the active object is not tracked")
    return obj


def version_mesh(context, obj, revision):
    """The object's file as committed in REVISION, parsed."""
    path = tracking.tracked_path(obj)
    data = tracking.mvcs(context).show_file(revision, path)
    return obj_io.parse_obj(data.decode("utf-8", "replace"), "%s:%s" % (revision, path))


class MVCS_OT_load_version(bpy.types.Operator):
    """Load the active object's file at the chosen commit, as a new object beside it or
    into its mesh"""
    bl_idname = "mvcs.load_version"
    bl_label = "Load version"
    bl_options = {"REGISTER", "UNDO"}

    revision: bpy.props.StringProperty(name="Revision", default="")
    mode: bpy.props.EnumProperty(name="Mode", items=(
        ("NEW", "As new object", "A new object beside the current one"),
        ("REPLACE", "Replace mesh", "Replace the active object's mesh data")), default="NEW")

    @reports_errors
    def execute(self, context):
        obj = tracked_active(context)
        rev = chosen_revision(context, self.revision)
        parsed = version_mesh(context, obj, rev)
        label = "%s@%s" % (obj.name, rev[:8])
        mesh = obj_io.build_mesh(bpy, label, parsed)
        if self.mode == "REPLACE":
            tracking.set_mesh(obj, mesh)
            self.report({"INFO"}, "%s now has the mesh of %s" % (obj.name, rev[:8]))
        else:
            new = tracking.new_object(context, label, mesh, like=obj, offset=1.0)
            new["mvcs_version_of"] = tracking.tracked_path(obj)
            new["mvcs_revision"] = rev
            self.report({"INFO"}, "Loaded %s" % new.name)
        return {"FINISHED"}


class MVCS_OT_show_changes(bpy.types.Operator):
    """Colour the active mesh's faces by what changed since the chosen commit (added
    green, moved blue, attributes orange, deleted as a red wire)"""
    bl_idname = "mvcs.show_changes"
    bl_label = "Show changes since"
    bl_options = {"REGISTER", "UNDO"}

    revision: bpy.props.StringProperty(name="Revision", default="")

    @reports_errors
    def execute(self, context):
        obj = tracked_active(context)
        rev = chosen_revision(context, self.revision)
        m = tracking.mvcs(context)
        path = tracking.tracked_path(obj)
        old_bytes = m.show_file(rev, path)
        if obj.mode == "EDIT":
            bpy.ops.object.mode_set(mode="OBJECT")
        diff_colour.clear(context, obj)
        # The current mesh goes to a temporary file, not the work tree: looking is no edit.
        with tempfile.TemporaryDirectory(prefix="mvcs-blender-") as tmp:
            old_file = os.path.join(tmp, "old.obj")
            new_file = os.path.join(tmp, "new.obj")
            with open(old_file, "wb") as f:
                f.write(old_bytes)
            with open(new_file, "w", encoding="utf-8", newline="\n") as f:
                f.write(tracking.mesh_text(obj))
            diff = m.run("diff", "--no-index", "--json", old_file, new_file, ok_codes=(0, 1)).json()
        old = obj_io.parse_obj(old_bytes.decode("utf-8", "replace"), "%s:%s" % (rev, path))
        kinds = diff_colour.face_kinds(diff, obj.data)
        diff_colour.paint(obj.data, kinds)
        diff_colour.deleted_overlay(context, obj, old, diff.get("faces_deleted", []))
        diff_colour.show_attribute_colours(context)
        counts = {k: sum(1 for kind, _ in kinds if kind == k) for k in ("added", "moved", "attribute")}
        summary = "since %s: %d added, %d moved, %d attributes, %d deleted" % (
            rev[:8], counts["added"], counts["moved"], counts["attribute"], len(diff.get("faces_deleted", [])))
        context.scene.mvcs.diff_summary = summary
        self.report({"INFO"}, summary)
        return {"FINISHED"}


class MVCS_OT_clear_changes(bpy.types.Operator):
    """Remove the change colours and the deleted-faces overlay"""
    bl_idname = "mvcs.clear_changes"
    bl_label = "Clear changes"
    bl_options = {"REGISTER", "UNDO"}

    @reports_errors
    def execute(self, context):
        obj = tracked_active(context)
        diff_colour.clear(context, obj)
        context.scene.mvcs.diff_summary = ""
        return {"FINISHED"}


def summarize(context, obj, n):
    """The object's history as n steps (`mvcs summarize --steps n`, 3DFlow): one line per
    step, its commits (indices, oldest 0) and faces, into the panel; returns the JSON."""
    s = tracking.mvcs(context).run("summarize", "--json", "--no-progress", "--steps", str(n),
                                   tracking.tracked_path(obj)).json()
    lines = []
    for i, step in enumerate(s["levels"][0]["steps"]):
        commits = step["commits"]
        shown = ",".join(str(c) for c in commits[:6]) + (",..." if len(commits) > 6 else "")
        lines.append("step %d: commit%s %s, +%d -%d faces" % (
            i + 1, "s" if len(commits) > 1 else "", shown, step["faces_added"], step["faces_deleted"]))
    context.scene.mvcs.summary_text = "\n".join(lines)
    return s


def summary_level_changed(state, context):
    """The panel's Steps slider re-summarizes as it moves (a property update cannot
    report, so a failure is shown in the summary's place)."""
    obj = context.active_object
    if obj is None or not tracking.tracked_path(obj):
        return
    try:
        summarize(context, obj, state.summary_level)
    except (MvcsError, OSError) as e:
        state.summary_text = str(e)


class MVCS_OT_summarize(bpy.types.Operator):
    """Summarize the active object's history as the panel's number of steps (3DFlow)"""
    bl_idname = "mvcs.summarize"
    bl_label = "Summarize history"

    steps: bpy.props.IntProperty(name="Steps", default=0, min=0,
                                 description="0: the panel's slider")

    @reports_errors
    def execute(self, context):
        obj = tracked_active(context)
        s = summarize(context, obj, self.steps or context.scene.mvcs.summary_level)
        self.report({"INFO"}, "%d commits in %d steps" % (len(s["commits"]), s["levels"][0]["n"]))
        return {"FINISHED"}


CLASSES = (MVCS_OT_load_version, MVCS_OT_show_changes, MVCS_OT_clear_changes, MVCS_OT_summarize)
