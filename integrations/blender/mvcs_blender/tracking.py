# Which objects are tracked (the custom property "mvcs_path" on the object: the file's
# path in the repository, relative to its root), and moving meshes between Blender and
# those files.
import os

import bmesh
import bpy

from . import obj_io
from .mvcs_cli import Mvcs, MvcsError
from . import preferences

PATH_PROP = "mvcs_path"


def repo_dir(context):
    d = context.scene.mvcs.repo_dir
    if d:
        return bpy.path.abspath(d)
    if bpy.data.filepath:
        return os.path.dirname(bpy.data.filepath)
    return ""


def mvcs(context):
    return Mvcs(preferences.binary(context), repo_dir(context))


def tracked_path(obj):
    p = obj.get(PATH_PROP) if obj is not None else None
    return p if isinstance(p, str) and p else None


def tracked_objects(scene):
    return [o for o in scene.objects if o.type == "MESH" and tracked_path(o)]


def check_path(path):
    if os.path.isabs(path) or ".." in path.replace("\\", "/").split("/"):
        raise MvcsError("'%s' must be a path inside the repository" % path)
    if not path.lower().endswith(".obj"):
        raise MvcsError("'%s': tracked meshes are OBJ files (.obj)" % path)


def mesh_arrays(obj):
    """Positions, faces and corner UVs of the object's own mesh (edit-mode changes
    included, modifiers not)."""
    if obj.mode == "EDIT":
        return obj_io.bmesh_arrays(bmesh.from_edit_mesh(obj.data))
    return obj_io.mesh_arrays(obj.data)


def mesh_text(obj):
    """The OBJ text of the object's own mesh."""
    return obj_io.obj_text(*mesh_arrays(obj))


def file_of(context, obj):
    return os.path.join(repo_dir(context), tracked_path(obj))


def export(context, obj):
    """Writes the object's mesh to its file in the work tree; returns the repo path. A file
    that already holds this mesh (by value) is left as it is, so the bytes another tool
    wrote (mvcs after a merge) are not rewritten for nothing."""
    path = tracked_path(obj)
    check_path(path)
    full = file_of(context, obj)
    if not differs_from_file(context, obj):
        return path
    os.makedirs(os.path.dirname(full), exist_ok=True)
    text = mesh_text(obj)
    with open(full, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    return path


def differs_from_file(context, obj):
    """Whether the object's mesh differs (by value: positions as 32-bit floats, faces as
    vertex lists, UVs, in order) from its work-tree file; a missing file differs."""
    full = file_of(context, obj)
    if not os.path.isfile(full):
        return True
    return not obj_io.same_mesh(obj_io.read_obj(full), *mesh_arrays(obj))


def set_mesh(obj, new_mesh):
    """Replaces the object's mesh data, keeping the object (and its transform)."""
    was_edit = obj.mode == "EDIT"
    if was_edit:
        bpy.ops.object.mode_set(mode="OBJECT")
    old = obj.data
    obj.data = new_mesh
    if old.users == 0:
        bpy.data.meshes.remove(old)
    if was_edit:
        bpy.ops.object.mode_set(mode="EDIT")


def reload_from_file(context, obj):
    """Loads the object's work-tree file into its mesh (after switch, merge, resolve)."""
    full = file_of(context, obj)
    if not os.path.isfile(full):
        return False
    parsed = obj_io.read_obj(full)
    set_mesh(obj, obj_io.build_mesh(bpy, obj.data.name, parsed))
    return True


def new_object(context, name, mesh, like=None, offset=0.0):
    obj = bpy.data.objects.new(name, mesh)
    context.scene.collection.objects.link(obj)
    if like is not None:
        obj.matrix_world = like.matrix_world.copy()
        if offset:
            width = max(like.dimensions[0], 1e-6) * 1.2
            obj.location[0] += width * offset
    return obj
