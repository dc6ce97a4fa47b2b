# Recording a modelling session for summaries (MeshFlow, thesis ch. 2).
#
# Every operator the artist runs on the recorded object becomes a step in steps.jsonl,
# the format `mvcs import-sequence` reads (../shared/data/workflows/*/steps.jsonl): its
# name, the thesis's tag, the camera position and the selected vertices; a step that
# changes the mesh also gets a snapshot (NNNN.obj, written as commits write files).
# Stopping runs import-sequence, so the commits carry the recorded operations.
#
# Where operators come from: in Blender's UI, the window manager lists the operators the
# artist ran (window_manager.operators); a timer reads new entries while recording. It
# does not list view navigation or undo, so the timer also looks at what changed with no
# listed operator: the view moved ("view3d.navigate", cam), or the mesh went back to an
# earlier state ("ed.undo", undo).
# Blender lists no operator called from Python, so scripts (and the tests) call
# note_operator() after each operator they run, the function the timer calls.
import hashlib
import json
import os
import shutil
import tempfile
import time

import bpy

from . import obj_io, tracking
from .mvcs_cli import MvcsError
from .reporting import reports_errors

# Prefixes and names of operators, by the thesis's tags (first match wins).
_TAGS = (
    ("undo", ("ed.undo", "ed.redo", "ed.undo_history")),
    ("cam", ("view3d.navigate", "view3d.rotate", "view3d.move", "view3d.zoom", "view3d.dolly", "view3d.view_",
             "view3d.ndof", "view3d.walk", "view3d.fly", "view3d.camera", "view3d.localview")),
    ("vis", ("mesh.hide", "mesh.reveal", "object.hide", "object.show", "view3d.toggle",
             "view3d.clip", "wm.context_toggle")),
    ("select", ("mesh.shortest_path", "mesh.edgering_select")),  # and any name with "select"
    ("trans", ("transform.", "mesh.vertices_smooth", "object.origin")),
    ("topo_c", ("mesh.primitive_", "object.add", "object.duplicate", "mesh.duplicate",
                "object.join", "mesh.separate")),
    ("topo_b", ("mesh.edge_face_add", "mesh.merge", "mesh.remove_doubles", "mesh.fill",
                "mesh.bridge", "mesh.vert_connect", "mesh.face_make_planar", "mesh.f2",
                "mesh.beautify", "mesh.rip", "mesh.edge_split", "mesh.split")),
    ("topo_a", ("mesh.loopcut", "mesh.subdivide", "mesh.extrude", "mesh.delete", "mesh.dissolve",
                "mesh.inset", "mesh.bevel", "mesh.knife", "mesh.poke", "mesh.spin", "mesh.screw",
                "mesh.solidify", "mesh.wireframe", "mesh.unsubdivide", "mesh.decimate",
                "mesh.offset_edge", "mesh.bisect", "mesh.quads_convert", "mesh.tris_convert")),
)


def tag_of(op, changed):
    """The thesis's tag of an operator ("mesh.extrude_region" -> "topo_a"). An operator not
    listed counts as a topology edit when it changed the mesh, else as a view change."""
    for tag, names in _TAGS:
        if tag == "select" and "select" in op:
            return tag
        if any(op.startswith(n) for n in names):
            return tag
    return "topo_a" if changed else "vis"


def idname_of(op):
    """'MESH_OT_extrude_region' -> 'mesh.extrude_region'."""
    name = op.bl_idname
    if "_OT_" in name:
        a, b = name.split("_OT_", 1)
        return a.lower() + "." + b
    return name


def camera_position(context):
    screen = context.screen or (context.window_manager.windows[0].screen
                                if context.window_manager.windows else None)
    for area in screen.areas if screen else []:
        if area.type == "VIEW_3D":
            r3d = area.spaces.active.region_3d
            return [round(c, 4) for c in r3d.view_matrix.inverted().translation]
    cam = context.scene.camera
    return [round(c, 4) for c in cam.location] if cam else [0.0, 0.0, 0.0]


class Session:
    """One recording: the object, its folder of snapshots and the steps so far."""

    def __init__(self, obj):
        self.object_name = obj.name
        self.path = tracking.tracked_path(obj)
        self.dir = tempfile.mkdtemp(prefix="mvcs-session-")
        self.steps = []
        self.snapshots = 0
        self.digest = None
        self.digests = set()  # of every state so far, to tell an undo
        self.seen = set()
        self.camera = camera_position(bpy.context)
        self.log = open(os.path.join(self.dir, "steps.jsonl"), "w", encoding="utf-8")
        self._snapshot(obj)

    def _object(self):
        obj = bpy.data.objects.get(self.object_name)
        if obj is None:
            raise MvcsError("the recorded object '%s' is gone" % self.object_name)
        return obj

    def _snapshot(self, obj, text=None):
        """Writes a snapshot when the mesh differs from the last one; returns its name."""
        text = tracking.mesh_text(obj) if text is None else text
        digest = hashlib.sha256(text.encode()).hexdigest()
        if digest != self.digest:
            name = "%04d.obj" % self.snapshots
            with open(os.path.join(self.dir, name), "w", encoding="utf-8", newline="\n") as f:
                f.write(text)
            self.snapshots += 1
            self.digest = digest
            self.digests.add(digest)
            return name, True
        return "%04d.obj" % (self.snapshots - 1), False

    def note_unlisted(self, context):
        """A change no listed operator made: a view move, an undo, another mesh edit."""
        obj = self._object()
        text = tracking.mesh_text(obj)
        digest = hashlib.sha256(text.encode()).hexdigest()
        if digest != self.digest:
            # Back to an earlier state is an undo. Any other change is an operator still
            # running (a modal extrude or move registers when it ends): its step comes then.
            return self.note(context, "ed.undo", text) if digest in self.digests else None
        camera = camera_position(context)
        if max(abs(a - b) for a, b in zip(camera, self.camera)) > 1e-4:
            return self.note(context, "view3d.navigate", text)
        return None

    def note(self, context, op, text=None):
        obj = self._object()
        snapshot, changed = self._snapshot(obj, text)
        if obj.mode == "EDIT":
            obj.update_from_editmode()
        selection = [v.index for v in obj.data.vertices if v.select][:64]
        self.camera = camera_position(context)
        step = {"step": len(self.steps), "op": op, "tag": tag_of(op, changed), "snapshot": snapshot,
                "camera": self.camera, "selection": selection}
        self.log.write(json.dumps(step) + "\n")
        self.log.flush()
        self.steps.append(step)
        return step

    def close(self):
        self.log.close()


_session = None


def session():
    return _session


def note_operator(context, op):
    """Records OP ("mesh.extrude_region") as the next step of the running session."""
    if _session is None:
        raise MvcsError("not recording")
    return _session.note(context, op)


def _poll_operators():
    """Timer: new entries of window_manager.operators become steps, else what changed
    without one. Polls about four times a second, less often when reading the mesh takes
    long (a big mesh), so recording never takes more than a third of Blender's time."""
    if _session is None:
        return None
    context = bpy.context
    started = time.monotonic()
    ops = list(context.window_manager.operators)
    new = [o for o in ops if o.as_pointer() not in _session.seen and not o.bl_idname.startswith("MVCS_OT")]
    _session.seen = {o.as_pointer() for o in ops}
    try:
        for o in new:
            _session.note(context, idname_of(o))
        if not new:
            _session.note_unlisted(context)
    except MvcsError as e:
        context.scene.mvcs.last_report = "Recording: %s" % e
    return max(0.25, 3 * (time.monotonic() - started))


def path_is_new(m, path):
    if os.path.exists(os.path.join(m.repo_dir, path)):
        return False
    try:
        m.run("show", "HEAD:%s" % path, text=False)
        return False
    except MvcsError:
        return True


class MVCS_OT_record_start(bpy.types.Operator):
    """Record every operator on the active tracked object as a step of a session"""
    bl_idname = "mvcs.record_start"
    bl_label = "Start recording"

    @reports_errors
    def execute(self, context):
        global _session
        obj = context.active_object
        if obj is None or not tracking.tracked_path(obj):
            raise MvcsError("track the active object first")
        if _session is not None:
            raise MvcsError("already recording '%s'" % _session.object_name)
        _session = Session(obj)
        _session.seen = {o.as_pointer() for o in context.window_manager.operators}
        context.scene.mvcs.recording = True
        if not bpy.app.timers.is_registered(_poll_operators):
            bpy.app.timers.register(_poll_operators, first_interval=0.2)
        self.report({"INFO"}, "Recording %s" % obj.name)
        return {"FINISHED"}


class MVCS_OT_record_stop(bpy.types.Operator):
    """Stop recording and commit the session, one commit per mesh change carrying its
    operations (mvcs import-sequence)"""
    bl_idname = "mvcs.record_stop"
    bl_label = "Stop recording"

    @reports_errors
    def execute(self, context):
        global _session
        s = _session
        if s is None:
            raise MvcsError("not recording")
        _session = None
        context.scene.mvcs.recording = False
        if bpy.app.timers.is_registered(_poll_operators):
            bpy.app.timers.unregister(_poll_operators)
        s.close()
        if not s.steps:
            shutil.rmtree(s.dir, ignore_errors=True)
            self.report({"INFO"}, "Nothing recorded")
            return {"CANCELLED"}
        m = tracking.mvcs(context)
        args = ["import-sequence", "-q", "--no-progress", "--path", s.path]
        where = "the current branch"
        if not path_is_new(m, s.path):
            # import-sequence makes a file's history from its first step, so a file the
            # branch already has gets the session as a workflow branch of its own.
            branch = "session-%s-%s" % (bpy.path.clean_name(s.object_name), time.strftime("%Y%m%d-%H%M%S"))
            taken, _ = m.branches()
            base, n = branch, 2
            while branch in taken:
                branch, n = "%s-%d" % (base, n), n + 1
            args += ["--branch", branch]
            where = "branch " + branch
        try:
            m.run(*args, s.dir)
        except MvcsError as e:
            raise MvcsError("%s (the session is kept in %s)" % (e, s.dir))
        shutil.rmtree(s.dir, ignore_errors=True)
        self.report({"INFO"}, "Committed %d steps (%d snapshots) on %s" % (len(s.steps), s.snapshots, where))
        from .ops_commit import refresh_all
        refresh_all(context)
        return {"FINISHED"}


CLASSES = (MVCS_OT_record_start, MVCS_OT_record_stop)


def unregister():
    global _session
    if bpy.app.timers.is_registered(_poll_operators):
        bpy.app.timers.unregister(_poll_operators)
    if _session is not None:
        _session.close()
        _session = None
