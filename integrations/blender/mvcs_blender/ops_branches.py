# Branches and merges: switch, merge, and after a mesh conflict the conflicting regions
# of both sides as objects of their own, with Keep ours/theirs per conflict.
#
# mvcs writes a conflicted OBJ with both sides of each conflict in groups
# mvcs-conflict-N-ours and mvcs-conflict-N-theirs (docs/json.md, status's "merge"). The
# tracked object shows the faces outside those groups (what merged); each group becomes
# an object "PATH conflict N ours|theirs".
import os
import re

import bpy

from . import obj_io, tracking
from .mvcs_cli import MvcsError
from .ops_commit import refresh_all, refresh_status
from .reporting import reports_errors

CONFLICT_PROP = "mvcs_conflict_of"
_GROUP = re.compile(r"^mvcs-conflict-(\d+)-(ours|theirs)$")


def require_clean(context):
    dirty = [tracking.tracked_path(o) for o in tracking.tracked_objects(context.scene)
             if tracking.differs_from_file(context, o)]
    if dirty:
        raise MvcsError("uncommitted changes in Blender (%s): commit them first" % ", ".join(dirty))


def remove_conflict_objects(context, path):
    for o in list(context.scene.objects):
        if o.get(CONFLICT_PROP) == path:
            mesh = o.data
            bpy.data.objects.remove(o)
            if mesh.users == 0:
                bpy.data.meshes.remove(mesh)


def load_work_file(context, obj):
    """Loads the object's work-tree file: all of it, or with conflict groups the merged
    faces into obj and each side of each conflict as its own object."""
    path = tracking.tracked_path(obj)
    full = tracking.file_of(context, obj)
    if not os.path.isfile(full):
        return []
    parsed = obj_io.read_obj(full)
    groups = {}
    rest = []
    for i, g in enumerate(parsed.face_groups):
        m = _GROUP.match(g)
        if m:
            groups.setdefault((int(m.group(1)), m.group(2)), []).append(i)
        else:
            rest.append(i)
    faces = None if not groups else rest
    tracking.set_mesh(obj, obj_io.build_mesh(bpy, obj.data.name, parsed, faces=faces))
    remove_conflict_objects(context, path)
    made = []
    for (number, side), fs in sorted(groups.items()):
        name = "%s conflict %d %s" % (path, number, side)
        o = tracking.new_object(context, name, obj_io.build_mesh(bpy, name, parsed, faces=fs), like=obj)
        o[CONFLICT_PROP] = path
        o["mvcs_conflict"] = number
        o["mvcs_side"] = side
        o.color = (0.2, 0.5, 1.0, 1.0) if side == "ours" else (1.0, 0.6, 0.1, 1.0)
        o.display_type = "SOLID" if side == "ours" else "WIRE"
        made.append(o)
    return made


def reload_all(context):
    for o in tracking.tracked_objects(context.scene):
        load_work_file(context, o)


def branch_name(op, context):
    """The operator's branch, else the panel's Branch field."""
    name = op.branch or context.scene.mvcs.new_branch
    if not name:
        raise MvcsError("name the branch in the Branch field")
    return name


def run_and_reload(context, *args):
    """Runs an mvcs command that rewrites the work tree (switch, merge; exit 1 is a merge
    stopped on conflicts), with Blender's tracked meshes committed before and reloaded
    after. Returns the Result."""
    require_clean(context)
    r = tracking.mvcs(context).run(*args, ok_codes=(0, 1) if args[0] == "merge" else (0,))
    reload_all(context)
    refresh_all(context)
    return r


class MVCS_OT_switch_branch(bpy.types.Operator):
    """Switch to a branch (or create it) and load the tracked meshes from it"""
    bl_idname = "mvcs.switch_branch"
    bl_label = "Switch branch"

    branch: bpy.props.StringProperty(name="Branch")
    create: bpy.props.BoolProperty(name="Create", default=False)

    @reports_errors
    def execute(self, context):
        name = branch_name(self, context)
        run_and_reload(context, "switch", "-q", *(["-c", name] if self.create else [name]))
        self.report({"INFO"}, "On branch %s" % name)
        return {"FINISHED"}


class MVCS_OT_merge(bpy.types.Operator):
    """Merge a branch into the current one; conflicts come in as objects to choose from"""
    bl_idname = "mvcs.merge"
    bl_label = "Merge"

    branch: bpy.props.StringProperty(name="Branch")

    @reports_errors
    def execute(self, context):
        name = branch_name(self, context)
        r = run_and_reload(context, "merge", "--no-progress", name)
        if r.code == 1:
            n = len(context.scene.mvcs.conflicts)
            self.report({"WARNING"}, "Merge stopped on %d conflict(s): keep ours or theirs for each" % n)
        else:
            self.report({"INFO"}, "Merged %s" % name)
        return {"FINISHED"}


class MVCS_OT_keep(bpy.types.Operator):
    """Settle one conflict of the merge with one side (mvcs resolve)"""
    bl_idname = "mvcs.keep"
    bl_label = "Keep"

    path: bpy.props.StringProperty(name="File")
    number: bpy.props.IntProperty(name="Conflict", min=1, default=1)
    side: bpy.props.EnumProperty(name="Side", items=(("ours", "Ours", ""), ("theirs", "Theirs", "")))

    @reports_errors
    def execute(self, context):
        m = tracking.mvcs(context)
        m.run("resolve", "-q", self.path, "--conflict", "%d=%s" % (self.number, self.side))
        for o in tracking.tracked_objects(context.scene):
            if tracking.tracked_path(o) == self.path:
                load_work_file(context, o)
        refresh_status(context)
        self.report({"INFO"}, "Conflict %d of %s: kept %s" % (self.number, self.path, self.side))
        return {"FINISHED"}


class MVCS_OT_merge_continue(bpy.types.Operator):
    """Commit the merge once every conflict has a side"""
    bl_idname = "mvcs.merge_continue"
    bl_label = "Finish merge"

    @reports_errors
    def execute(self, context):
        tracking.mvcs(context).run("merge", "--continue", "--no-progress")
        refresh_all(context)
        self.report({"INFO"}, "Merge committed")
        return {"FINISHED"}


class MVCS_OT_merge_abort(bpy.types.Operator):
    """Undo the merge in progress and reload the tracked meshes"""
    bl_idname = "mvcs.merge_abort"
    bl_label = "Abort merge"

    @reports_errors
    def execute(self, context):
        tracking.mvcs(context).run("merge", "--abort")
        reload_all(context)
        refresh_status(context)
        return {"FINISHED"}


CLASSES = (MVCS_OT_switch_branch, MVCS_OT_merge, MVCS_OT_keep, MVCS_OT_merge_continue,
           MVCS_OT_merge_abort)
