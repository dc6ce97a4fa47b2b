# What the panels show, kept on the scene: the repository folder, the commit message,
# the last status, the log of the active object's file, the branches and the conflicts
# of a merge in progress. Refreshed by the operators from mvcs's JSON.
import bpy


class MvcsLogEntry(bpy.types.PropertyGroup):
    commit: bpy.props.StringProperty()
    author: bpy.props.StringProperty()
    date: bpy.props.StringProperty()
    message: bpy.props.StringProperty()


class MvcsConflict(bpy.types.PropertyGroup):
    path: bpy.props.StringProperty()
    number: bpy.props.IntProperty()
    ours_faces: bpy.props.IntProperty()
    theirs_faces: bpy.props.IntProperty()
    choice: bpy.props.StringProperty()


class MvcsSceneState(bpy.types.PropertyGroup):
    repo_dir: bpy.props.StringProperty(
        name="Repository", subtype="DIR_PATH", default="",
        description="The mvcs work tree; empty: the folder of the .blend file")
    message: bpy.props.StringProperty(name="Message", default="")
    branch: bpy.props.StringProperty(name="Branch")
    changed: bpy.props.StringProperty(description="Tracked files with changes, comma separated")
    last_report: bpy.props.StringProperty()
    log: bpy.props.CollectionProperty(type=MvcsLogEntry)
    log_index: bpy.props.IntProperty(default=0)
    new_branch: bpy.props.StringProperty(name="Branch", default="")
    merging: bpy.props.BoolProperty(default=False)
    conflicts: bpy.props.CollectionProperty(type=MvcsConflict)
    diff_summary: bpy.props.StringProperty()
    recording: bpy.props.BoolProperty(default=False)
    summary_level: bpy.props.IntProperty(name="Steps", default=8, min=1, soft_max=50,
                                         update=lambda self, context: _summary_level_changed(self, context))
    summary_text: bpy.props.StringProperty()


def _summary_level_changed(state, context):
    from .ops_history import summary_level_changed
    summary_level_changed(state, context)


CLASSES = (MvcsLogEntry, MvcsConflict, MvcsSceneState)


def register():
    bpy.types.Scene.mvcs = bpy.props.PointerProperty(type=MvcsSceneState)


def unregister():
    del bpy.types.Scene.mvcs
