# Recording in Blender's UI: a real window (under Xvfb) where keys go through Blender's
# event system, so operators run as an artist runs them and Blender lists them in
# window_manager.operators; the recorder's timer turns them into steps, and sees the
# view move (numpad orbit) and an undo (Ctrl+Z) that Blender does not list.
#
#   xvfb-run -a blender --factory-startup --enable-event-simulate --python ui_recording.py -- ARGS
#
# A timer drives the session, one key at a time, each time waiting (up to 15 s) for the
# recorder to have taken the step it expects. Any failure exits Blender with status 1.
import os
import sys
import time
import traceback

import bpy

sys.path.insert(0, os.path.dirname(__file__))
import harness  # noqa: E402

bpy.context.preferences.view.show_splash = False
bpy.context.preferences.view.smooth_view = 0  # a view move ends within one event


def fail():
    traceback.print_exc()
    sys.stdout.flush()
    os._exit(1)


def view3d():
    win = bpy.context.window_manager.windows[0]
    area = [a for a in win.screen.areas if a.type == "VIEW_3D"][0]
    region = [r for r in area.regions if r.type == "WINDOW"][0]
    return win, area, region


def press(key, **mods):
    win, _, region = view3d()
    x, y = region.x + region.width // 2, region.y + region.height // 2
    win.event_simulate(type=key, value="PRESS", x=x, y=y, **mods)
    win.event_simulate(type=key, value="RELEASE", x=x, y=y, **mods)


def move_mouse(dx):
    win, _, region = view3d()
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=region.x + region.width // 2 + dx,
                       y=region.y + region.height // 2)


# (what to do, the step the recorder must then have taken)
ACTIONS = [
    (lambda: press("TAB"), "object.editmode_toggle"),
    (lambda: press("A"), "mesh.select_all"),
    (lambda: (press("E"), move_mouse(60), press("RET")), "mesh.extrude_region_move"),
    (lambda: (press("G"), press("X"), move_mouse(140), press("RET")), "transform.translate"),
    (lambda: press("Z", ctrl=True), "ed.undo"),
    (lambda: press("NUMPAD_4"), "view3d.navigate"),
    (lambda: press("H"), "mesh.hide"),
    (lambda: press("H", alt=True), "mesh.reveal"),
    (lambda: (press("S"), move_mouse(90), press("RET")), "transform.resize"),
]


class Driver:
    def __init__(self):
        self.env = None
        self.next = 0
        self.waiting = None
        self.deadline = 0.0

    def tick(self):
        try:
            return self._tick()
        except BaseException:
            fail()

    def _tick(self):
        from_steps = lambda: [s["op"] for s in self.recording.session().steps]  # noqa: E731
        if self.env is None:
            self.env = harness.Env()
            self.env.install_addon()
            from mvcs_blender import recording
            self.recording = recording
            cube = bpy.data.objects["Cube"]
            bpy.context.view_layer.objects.active = cube
            win, area, region = view3d()
            with bpy.context.temp_override(window=win, area=area, region=region):
                bpy.ops.mvcs.track(path="cube.obj")
                bpy.ops.mvcs.record_start()
            move_mouse(0)
            return 0.3
        if self.waiting is not None:
            if self.waiting in from_steps():
                self.waiting = None
            elif time.monotonic() > self.deadline:
                raise AssertionError("no step %s; the steps: %s" % (self.waiting, from_steps()))
            else:
                return 0.1
        if self.next < len(ACTIONS):
            action, self.waiting = ACTIONS[self.next]
            self.next += 1
            self.deadline = time.monotonic() + 15
            action()
            return 0.1
        self.finish()
        return None

    def finish(self):
        env, steps = self.env, list(self.recording.session().steps)
        ops = [s["op"] for s in steps]
        assert ops == [w for _, w in ACTIONS], ops
        tags = [s["tag"] for s in steps]
        assert tags == ["vis", "select", "topo_a", "trans", "undo", "cam", "vis", "vis", "trans"], tags
        snap = [s["snapshot"] for s in steps]
        assert snap[2] != snap[1] and snap[3] != snap[2] and snap[5] == snap[4] and snap[8] != snap[7], snap
        folder = self.recording.session().dir
        read = lambda name: open(os.path.join(folder, name), "rb").read()  # noqa: E731
        assert read(snap[4]) == read(snap[2]), "the undo did not bring back the extruded mesh"
        assert steps[5]["camera"] != steps[4]["camera"], "the orbit did not move the recorded camera"
        cube = bpy.data.objects["Cube"]
        win, area, region = view3d()
        with bpy.context.temp_override(window=win, area=area, region=region):
            bpy.ops.object.mode_set(mode="OBJECT")
            bpy.ops.mvcs.record_stop()
        log = env.json("log", "--json")[::-1]
        assert [(x["op"], x["tag"]) for c in log for x in c["operations"]] == list(zip(ops, tags))
        harness.assert_same(harness.parse_obj(env.mvcs("show", "HEAD:cube.obj")), cube, "the last step")
        print("PASS ui_recording: %d steps, %d commits" % (len(steps), len(log)))
        sys.stdout.flush()
        os._exit(0)


driver = Driver()
bpy.app.timers.register(driver.tick, first_interval=1.0)
