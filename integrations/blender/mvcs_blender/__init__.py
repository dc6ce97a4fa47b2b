# mvcs for Blender: track mesh objects as OBJ files of an mvcs repository, commit, read
# their history, colour what changed, switch and merge branches, settle mesh conflicts,
# and record a modelling session as commits carrying its operations. Every repository
# action runs the mvcs binary (mvcs_cli.py); nothing here links mvcs's C++.
bl_info = {
    "name": "mvcs",
    "author": "mvcs",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "3D View > Sidebar > mvcs",
    "description": "Version control for meshes with mvcs: commit, history, diff, branches, merges",
    "category": "System",
}

import bpy

from . import preferences, state, ops_commit, ops_history, ops_branches, recording, panels

_MODULES = (state, ops_commit, ops_history, ops_branches, recording, panels)


def _classes():
    yield preferences.MvcsPreferences
    for m in _MODULES:
        yield from getattr(m, "CLASSES", ())


def register():
    for c in _classes():
        bpy.utils.register_class(c)
    for m in _MODULES:
        if hasattr(m, "register"):
            m.register()


def unregister():
    for m in reversed(_MODULES):
        if hasattr(m, "unregister"):
            m.unregister()
    for c in reversed(list(_classes())):
        bpy.utils.unregister_class(c)
