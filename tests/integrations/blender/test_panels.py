# The sidebar panels draw in every state (no object, untracked, tracked, merge with
# conflicts, history listed), and everything they show exists: each property on its
# data, each operator registered. Headless Blender has no region to draw into, so the
# panels draw into a layout that checks each call.
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402


class Props:
    """What `layout.operator()` returns: accepts only the operator's own properties."""

    def __init__(self, idname, log):
        object.__setattr__(self, "_names", {p.identifier for p in getattr(bpy.ops.mvcs, idname.split(".")[1]).get_rna_type().properties})
        object.__setattr__(self, "_log", log)

    def __setattr__(self, key, value):
        assert key in self._names, "operator has no property %s" % key
        self._log.append(("set", key, value))


class Layout:
    def __init__(self, log):
        self.log = log

    def column(self, **_):
        return self

    row = box = column

    def split(self, factor=0.5, **_):
        assert 0 < factor < 1
        return self

    def label(self, text="", **_):
        self.log.append(("label", text))

    def prop(self, data, name, **_):
        if name.startswith('["'):
            assert name[2:-2] in data.keys(), "no custom property %s" % name
        else:
            assert name in data.bl_rna.properties, "%s has no property %s" % (data, name)
        self.log.append(("prop", name))

    def operator(self, idname, **_):
        module, name = idname.split(".")
        assert module == "mvcs" and hasattr(bpy.ops.mvcs, name), "no operator %s" % idname
        assert name in dir(bpy.ops.mvcs), "operator %s is not registered" % idname
        self.log.append(("operator", idname))
        return Props(idname, self.log)

    def template_list(self, list_type, list_id, data, prop, active_data, active_prop, **_):
        assert hasattr(bpy.types, list_type), "no UIList %s" % list_type
        assert prop in data.bl_rna.properties and active_prop in active_data.bl_rna.properties
        self.log.append(("list", prop))


def draw_all(context):
    from mvcs_blender import panels
    log = []
    for cls in panels.CLASSES:
        if issubclass(cls, bpy.types.Panel):
            cls.draw(type("Drawn", (), {"layout": Layout(log)})(), context)
    return log


def test_panels(env):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    env.install_addon()
    ctx = bpy.context
    log = draw_all(ctx)
    assert ("operator", "mvcs.commit") in log and ("operator", "mvcs.track") not in log
    bpy.ops.wm.obj_import(filepath=env.mesh_path("c3d_suzanne.obj"))
    ctx.view_layer.objects.active = ctx.selected_objects[0]
    assert ("operator", "mvcs.track") in draw_all(ctx)
    obj = harness.tracked_mesh(env, "c3d_suzanne.obj", "s.obj", "base")
    ctx = bpy.context
    log = draw_all(ctx)
    assert ("prop", '["mvcs_path"]') in log and ("label", "Branch: main") in log, log
    assert ("list", "log") in log and ("operator", "mvcs.record_start") in log
    entry = ctx.scene.mvcs.log[0]
    assert ("label", "Blender Test, %s" % entry.date) in log, log
    items = []
    bpy.types.MVCS_UL_log.draw_item(None, ctx, Layout(items), ctx.scene.mvcs, entry, 0, None, "log_index", 0)
    assert items == [("label", entry.commit[:8]), ("label", "base")], items
    assert ("label", "Not stored: shape keys,") in log and ("label", "skin weights, normals, materials") in log
    # A merge in progress shows Keep ours / Keep theirs per conflict.
    bpy.ops.mvcs.switch_branch(branch="b", create=True)
    for v in obj.data.vertices[:20]:
        v.co.x -= 0.3
    bpy.ops.mvcs.commit(message="b")
    bpy.ops.mvcs.switch_branch(branch="main")
    for v in obj.data.vertices[:20]:
        v.co.x += 0.3
    bpy.ops.mvcs.commit(message="main")
    bpy.ops.mvcs.merge(branch="b")
    log = draw_all(ctx)
    keeps = [e for e in log if e == ("operator", "mvcs.keep")]
    assert len(keeps) == 2 * len(ctx.scene.mvcs.conflicts) and keeps, log
    assert ("set", "side", "theirs") in log and ("operator", "mvcs.merge_continue") in log
    bpy.ops.mvcs.record_start()
    assert ("operator", "mvcs.record_stop") in draw_all(ctx)


harness.run(test_panels)
