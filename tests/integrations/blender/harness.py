# Shared set-up of the Blender tests: arguments after "--", a temporary mvcs identity and
# config, the add-on installed from the build's zip into this test's own user folder and
# enabled, a fresh repository, and an OBJ reader of its own (not the add-on's) to check
# what mvcs committed against what Blender holds.
import argparse
import json
import os
import shutil
import subprocess
import sys
import time
import traceback

import bpy


class Env:
    def __init__(self):
        argv = sys.argv[sys.argv.index("--") + 1:]
        p = argparse.ArgumentParser()
        p.add_argument("--mvcs", required=True)
        p.add_argument("--shared", required=True)
        p.add_argument("--addon", required=True)
        p.add_argument("--work", required=True)
        a = p.parse_args(argv)
        self.mvcs_bin, self.shared, self.addon = a.mvcs, a.shared, a.addon
        self.work = a.work
        shutil.rmtree(self.work, ignore_errors=True)
        os.makedirs(self.work)
        self.repo = os.path.join(self.work, "repo")
        os.makedirs(self.repo)
        os.environ.update(MVCS_AUTHOR_NAME="Blender Test", MVCS_AUTHOR_EMAIL="test@example.org",
                          MVCS_CONFIG_GLOBAL=os.path.join(self.work, "mvcsconfig"))
        self.mvcs("init", "-q")

    def mesh_path(self, name):
        return os.path.join(self.shared, "data", "meshes", name)

    def mvcs(self, *args, ok=(0,)):
        p = subprocess.run([self.mvcs_bin, *args], cwd=self.repo, capture_output=True)
        if p.returncode not in ok:
            raise AssertionError("mvcs %s exited %d: %s" % (" ".join(args), p.returncode,
                                                            p.stderr.decode(errors="replace")))
        return p.stdout

    def json(self, *args, ok=(0,)):
        return json.loads(self.mvcs(*args, ok=ok))

    def install_addon(self):
        bpy.ops.preferences.addon_install(filepath=self.addon, overwrite=True)
        import addon_utils
        mod = addon_utils.enable("mvcs_blender", default_set=True, handle_error=None)
        assert mod is not None, "the add-on did not enable"
        installed = bpy.utils.user_resource("SCRIPTS", path="addons")
        assert os.path.realpath(mod.__file__).startswith(os.path.realpath(self.work)), \
            "the add-on loaded from %s, not from this test's user folder %s" % (mod.__file__, installed)
        prefs = bpy.context.preferences.addons["mvcs_blender"].preferences
        prefs.mvcs_binary = self.mvcs_bin
        bpy.context.scene.mvcs.repo_dir = self.repo
        return mod


def tracked_mesh(env, mesh, path, message):
    """A fresh Blender with the add-on, one real mesh imported by Blender's own importer,
    tracked as PATH and committed; returns the object."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    env.install_addon()
    bpy.ops.wm.obj_import(filepath=env.mesh_path(mesh))
    obj = bpy.context.selected_objects[0]
    bpy.context.view_layer.objects.active = obj
    bpy.ops.mvcs.track(path=path)
    bpy.ops.mvcs.commit(message=message)
    return obj


def parse_obj(data):
    """Positions and faces (0-based vertex lists, in order) of OBJ text."""
    verts, faces = [], []
    for line in data.decode().splitlines():
        p = line.split()
        if not p:
            continue
        if p[0] == "v":
            verts.append(tuple(float(x) for x in p[1:4]))
        elif p[0] == "f":
            faces.append([int(c.split("/")[0]) - 1 for c in p[1:]])
    return verts, faces


def blender_mesh(obj):
    """Positions (as Blender's 32-bit floats) and polygons (loop order) of obj's mesh."""
    if obj.mode == "EDIT":
        obj.update_from_editmode()
    m = obj.data
    loops = [l.vertex_index for l in m.loops]
    return ([tuple(v.co) for v in m.vertices],
            [loops[p.loop_start:p.loop_start + p.loop_total] for p in m.polygons])


def f32(t):
    import struct
    return tuple(struct.unpack("<3f", struct.pack("<3f", *t)))


def assert_same(committed, obj, what):
    verts, faces = committed
    bverts, bfaces = blender_mesh(obj)
    assert len(verts) == len(bverts), "%s: %d vertices committed, Blender has %d" % (what, len(verts), len(bverts))
    assert len(faces) == len(bfaces), "%s: %d faces committed, Blender has %d" % (what, len(faces), len(bfaces))
    for i, (a, b) in enumerate(zip(verts, bverts)):
        assert f32(a) == b, "%s: vertex %d is %r committed, %r in Blender" % (what, i, a, b)
    for i, (a, b) in enumerate(zip(faces, bfaces)):
        assert a == b, "%s: face %d is %r committed, %r in Blender" % (what, i, a, b)


def run(test):
    t0 = time.time()
    try:
        env = Env()
        test(env)
    except BaseException:
        traceback.print_exc()
        sys.stdout.flush()
        sys.exit(1)
    print("PASS %s (%.1f s)" % (test.__name__, time.time() - t0))
