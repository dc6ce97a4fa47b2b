# Tracking objects, status and commit (also on save).
import os
import time

import bpy
from bpy.app.handlers import persistent

from . import obj_io, preferences, tracking
from .mvcs_cli import MvcsError
from .reporting import reports_errors


def refresh_status(context):
    """Reads `mvcs status --json` into the scene state: branch, changed files, merge."""
    st = context.scene.mvcs
    m = tracking.mvcs(context)
    status = m.status()
    st.branch = status.get("branch") or "(detached)"
    listed = {c["path"] for c in status.get("staged", []) + status.get("unstaged", [])}
    listed |= set(status.get("untracked", []))
    changed = []
    for obj in tracking.tracked_objects(context.scene):
        path = tracking.tracked_path(obj)
        if path in listed or tracking.differs_from_file(context, obj):
            changed.append(path)
    st.changed = ", ".join(sorted(set(changed)))
    merge = status.get("merge")
    st.merging = merge is not None
    st.conflicts.clear()
    for u in (merge or {}).get("unmerged", []):
        for c in u.get("conflicts", []):
            item = st.conflicts.add()
            item.path, item.number = u["path"], c["number"]
            item.ours_faces, item.theirs_faces = c["ours_faces"], c["theirs_faces"]
            item.choice = c.get("choice") or ""
    return status


def refresh_log(context, obj):
    st = context.scene.mvcs
    st.log.clear()
    path = tracking.tracked_path(obj)
    if not path:
        return []
    entries = tracking.mvcs(context).log(path)
    for c in entries:
        item = st.log.add()
        item.commit = c["id"]
        item.author = c["author"]["name"]
        tz = c["author"].get("tz", 0)  # the author's own clock, as git log shows it
        item.date = time.strftime("%Y-%m-%d %H:%M", time.gmtime(c["author"]["time"] + 60 * tz)) + \
            " %s%02d%02d" % ("-" if tz < 0 else "+", abs(tz) // 60, abs(tz) % 60)
        item.message = c["message"].strip().split("\n")[0]
    st.log_index = min(st.log_index, max(len(entries) - 1, 0))
    return entries


def refresh_all(context):
    """Status, then the active object's history, into the panels."""
    refresh_status(context)
    refresh_log(context, context.active_object)


def commit_tracked(context, message):
    """Writes every tracked object to its file, stages and commits them. Returns the
    number of paths committed (0: nothing had changed)."""
    objs = tracking.tracked_objects(context.scene)
    if not objs:
        raise MvcsError("no tracked objects: track the active object first")
    if not message.strip():
        raise MvcsError("the commit needs a message")
    m = tracking.mvcs(context)
    status = m.status()
    if status.get("merge") is not None:
        raise MvcsError("a merge is in progress: keep ours or theirs for each conflict, then Finish merge")
    paths = [tracking.export(context, o) for o in objs]
    m.run("add", "--", *paths)
    staged = m.status().get("staged", [])
    if not staged:
        return 0
    m.run("commit", "-q", "-m", message)
    return len(staged)


class MVCS_OT_track(bpy.types.Operator):
    """Track the active mesh object as a file of the repository"""
    bl_idname = "mvcs.track"
    bl_label = "Track"
    bl_options = {"REGISTER", "UNDO"}

    path: bpy.props.StringProperty(name="File", default="",
                                   description="Path in the repository (default: OBJECT.obj)")

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.type == "MESH"

    @reports_errors
    def execute(self, context):
        obj = context.active_object
        path = self.path or (bpy.path.clean_name(obj.name) + ".obj")
        tracking.check_path(path)
        obj[tracking.PATH_PROP] = path
        self.report({"INFO"}, "%s tracked as %s" % (obj.name, path))
        return {"FINISHED"}


class MVCS_OT_open_file(bpy.types.Operator):
    """Load a mesh file of the repository as a new tracked object"""
    bl_idname = "mvcs.open_file"
    bl_label = "Open from repository"
    bl_options = {"REGISTER", "UNDO"}

    path: bpy.props.StringProperty(name="File")

    @reports_errors
    def execute(self, context):
        tracking.check_path(self.path)
        full = os.path.join(tracking.repo_dir(context), self.path)
        parsed = obj_io.read_obj(full)
        name = os.path.splitext(os.path.basename(self.path))[0]
        obj = tracking.new_object(context, name, obj_io.build_mesh(bpy, name, parsed))
        obj[tracking.PATH_PROP] = self.path
        for o in context.view_layer.objects:
            o.select_set(False)
        context.view_layer.objects.active = obj
        obj.select_set(True)
        return {"FINISHED"}


class MVCS_OT_refresh(bpy.types.Operator):
    """Read the branch, changes and the active object's history from mvcs"""
    bl_idname = "mvcs.refresh"
    bl_label = "Refresh"

    @reports_errors
    def execute(self, context):
        refresh_all(context)
        return {"FINISHED"}


class MVCS_OT_commit(bpy.types.Operator):
    """Write the tracked objects to their files (vertex order and n-gons kept, no
    modifiers) and commit them"""
    bl_idname = "mvcs.commit"
    bl_label = "Commit"

    message: bpy.props.StringProperty(name="Message", default="",
                                      description="Default: the panel's message")

    @reports_errors
    def execute(self, context):
        st = context.scene.mvcs
        n = commit_tracked(context, self.message or st.message)
        if n == 0:
            self.report({"INFO"}, "Nothing to commit: the tracked files are unchanged")
        else:
            self.report({"INFO"}, "Committed %d file(s)" % n)
            st.message = ""
        refresh_all(context)
        return {"FINISHED"}


@persistent
def commit_on_save(_dummy=None):
    context = bpy.context
    try:
        if not preferences.preferences(context).commit_on_save:
            return
        if not tracking.tracked_objects(context.scene):
            return
        name = bpy.path.basename(bpy.data.filepath)
        n = commit_tracked(context, "Save %s" % name)
        context.scene.mvcs.last_report = ("Committed on save: %d file(s)" % n) if n else "Saved; nothing to commit"
    except (MvcsError, obj_io.ObjError, OSError) as e:
        # A handler cannot report through an operator; the panel shows the last message.
        context.scene.mvcs.last_report = "Commit on save failed: %s" % e
        print("mvcs:", context.scene.mvcs.last_report)


CLASSES = (MVCS_OT_track, MVCS_OT_open_file, MVCS_OT_refresh, MVCS_OT_commit)


def register():
    bpy.app.handlers.save_post.append(commit_on_save)


def unregister():
    if commit_on_save in bpy.app.handlers.save_post:
        bpy.app.handlers.save_post.remove(commit_on_save)
