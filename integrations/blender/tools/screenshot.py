# Makes the README's picture of the panels in a real Blender window (under Xvfb, with
# Mesa's software GL): a repository with two commits of Suzanne, the change colours
# since the first, the mvcs tab open in the sidebar.
#
#   BLENDER_USER_SCRIPTS=$(mktemp -d) xvfb-run -s "-screen 0 1600x1000x24" \
#     blender --factory-startup --enable-event-simulate --python integrations/blender/tools/screenshot.py -- \
#     build/mvcs build/mvcs_blender.zip ../shared/data/meshes/c3d_suzanne.obj OUT.png
import os
import subprocess
import sys
import tempfile

import bmesh
import bpy

mvcs, addon, mesh, out = sys.argv[sys.argv.index("--") + 1:]
mvcs, addon, mesh, out = (os.path.abspath(p) for p in (mvcs, addon, mesh, out))
repo = tempfile.mkdtemp(prefix="mvcs-screenshot-")
os.environ.update(MVCS_AUTHOR_NAME="Ada Artist", MVCS_AUTHOR_EMAIL="ada@studio.example",
                  MVCS_CONFIG_GLOBAL=os.path.join(repo, ".config"))
subprocess.run([mvcs, "init", "-q"], cwd=repo, check=True)
bpy.context.preferences.view.show_splash = False


def setup():
    bpy.ops.preferences.addon_install(filepath=addon, overwrite=True)
    import addon_utils
    addon_utils.enable("mvcs_blender", default_set=True)
    bpy.context.preferences.addons["mvcs_blender"].preferences.mvcs_binary = mvcs
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    bpy.context.scene.mvcs.repo_dir = repo
    bpy.ops.wm.obj_import(filepath=mesh)
    obj = bpy.context.selected_objects[0]
    obj.name = "suzanne"
    bpy.context.view_layer.objects.active = obj
    bpy.ops.mvcs.track(path="suzanne.obj")
    bpy.ops.mvcs.commit(message="Block out the head")
    bm = bmesh.new()
    bm.from_mesh(obj.data)
    bm.faces.ensure_lookup_table()
    faces = [bm.faces[i] for i in (60, 61, 62)]
    res = bmesh.ops.extrude_face_region(bm, geom=faces)
    bmesh.ops.delete(bm, geom=faces, context="FACES")
    bmesh.ops.translate(bm, verts=[e for e in res["geom"] if isinstance(e, bmesh.types.BMVert)], vec=(0, -0.3, 0))
    bm.verts.ensure_lookup_table()
    for v in bm.verts[300:340]:
        v.co.z += 0.08
    bm.faces.ensure_lookup_table()
    bmesh.ops.delete(bm, geom=[bm.faces[i] for i in (200, 201)], context="FACES_ONLY")
    bm.to_mesh(obj.data)
    bm.free()
    bpy.ops.mvcs.commit(message="Horns and a brow lift")
    bpy.context.scene.mvcs.message = "Open the mouth"
    win = bpy.context.window_manager.windows[0]
    for area in win.screen.areas:
        if area.type == "VIEW_3D":
            space = area.spaces.active
            space.show_region_ui = True
            space.overlay.show_floor = False
            region = [r for r in area.regions if r.type == "WINDOW"][0]
            with bpy.context.temp_override(window=win, area=area, region=region):
                bpy.context.scene.mvcs.log_index = 1
                bpy.ops.mvcs.show_changes()
                bpy.ops.view3d.view_axis(type="FRONT")
                bpy.ops.view3d.view_selected()
            # Blender 3.4 has no API for the sidebar's tab: click it, as an artist would
            # (the tabs run down the sidebar's right edge: Item, Tool, View, mvcs).
            ui = [r for r in area.regions if r.type == "UI"][0]
            step.click = (ui.x + ui.width - 12, ui.y + ui.height - 160)
    return 1.0


def shoot():
    win = bpy.context.window_manager.windows[0]
    with bpy.context.temp_override(window=win, screen=win.screen, area=win.screen.areas[0]):
        bpy.ops.screen.screenshot(filepath=out)
    print("SCREENSHOT", out)
    bpy.ops.wm.quit_blender()


def step():
    step.n = getattr(step, "n", 0) + 1
    if step.n == 1:
        return setup()
    if step.n == 2:
        win = bpy.context.window_manager.windows[0]
        x, y = step.click
        win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)
        win.event_simulate(type="LEFTMOUSE", value="PRESS", x=x, y=y)
        win.event_simulate(type="LEFTMOUSE", value="RELEASE", x=x, y=y)
        return 2.0
    shoot()
    return None


bpy.app.timers.register(step, first_interval=1.0)
