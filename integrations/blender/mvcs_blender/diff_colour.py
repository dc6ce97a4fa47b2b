# "Show changes since…": the face colours of the active mesh from a mesh diff in the
# schema of `mvcs diff --json` (docs/json.md), with the current mesh as the diff's b side
# and the older version as its a side. A face the diff adds is green; a face with a moved
# vertex blue, darker the farther it moved (relative to the largest move); a face whose
# attributes changed orange; others grey. Faces the older version had and the current
# one does not come in as a red wire overlay object.
import bpy

from . import obj_io

ATTRIBUTE = "mvcs_changes"
OVERLAY_PROP = "mvcs_changes_of"

GREEN = (0.1, 0.8, 0.1, 1.0)
ORANGE = (1.0, 0.5, 0.0, 1.0)
GREY = (0.8, 0.8, 0.8, 1.0)
RED = (1.0, 0.0, 0.0, 1.0)


def blue(t):
    """Blue for a move of t in [0, 1] of the largest move: light for small, deep for large."""
    return (0.6 * (1.0 - t), 0.7 * (1.0 - t) + 0.1, 1.0, 1.0)


def face_kinds(diff, mesh):
    """A list over the mesh's polygons of (kind, amount), kind one of 'added', 'moved',
    'attribute' or None; added wins over moved, moved over attribute."""
    added = set(diff.get("faces_added", []))
    attr = {pair[1] for pair in diff.get("faces_attributes_changed", [])}
    moved = {}
    for ia, ib, dist in diff.get("vertices_moved", []):
        moved[ib] = dist if dist is not None else 0.0
    top = max(moved.values(), default=0.0) or 1.0
    loop_verts = [l.vertex_index for l in mesh.loops]
    kinds = []
    for i, p in enumerate(mesh.polygons):
        if i in added:
            kinds.append(("added", 0.0))
            continue
        d = max((moved[v] for v in loop_verts[p.loop_start:p.loop_start + p.loop_total] if v in moved),
                default=None)
        if d is not None:
            kinds.append(("moved", d / top))
        elif i in attr:
            kinds.append(("attribute", 0.0))
        else:
            kinds.append((None, 0.0))
    return kinds


def colour_of(kind, amount):
    return {"added": GREEN, "attribute": ORANGE, None: GREY}.get(kind) or blue(amount)


def paint(mesh, kinds):
    """Writes the colours into a corner-domain colour attribute (what solid shading's
    'Attribute' colour shows) and makes it the active one."""
    if ATTRIBUTE in mesh.color_attributes:
        mesh.color_attributes.remove(mesh.color_attributes[ATTRIBUTE])
    layer = mesh.color_attributes.new(ATTRIBUTE, "FLOAT_COLOR", "CORNER")
    colours = [0.0] * (4 * len(mesh.loops))
    for p, (kind, amount) in zip(mesh.polygons, kinds):
        c = colour_of(kind, amount)
        for k in range(p.loop_start, p.loop_start + p.loop_total):
            colours[4 * k:4 * k + 4] = c
    layer.data.foreach_set("color", colours)
    mesh.color_attributes.active_color = layer
    mesh.update()


def show_attribute_colours(context):
    for area in context.screen.areas if context.screen else []:
        if area.type == "VIEW_3D":
            shading = area.spaces.active.shading
            shading.type = "SOLID"
            shading.color_type = "VERTEX"
            shading.wireframe_color_type = "OBJECT"  # the overlay's wire in its red


def deleted_overlay(context, obj, old_mesh, deleted):
    """An object with the older version's deleted faces, drawn as a red wire over obj."""
    if not deleted:
        return None
    mesh = obj_io.build_mesh(bpy, obj.name + " deleted", old_mesh, faces=sorted(deleted))
    over = bpy.data.objects.new(obj.name + " deleted", mesh)
    context.scene.collection.objects.link(over)
    over.matrix_world = obj.matrix_world.copy()
    over.display_type = "WIRE"
    over.show_in_front = True
    over.color = RED
    over[OVERLAY_PROP] = obj.name
    mat = bpy.data.materials.get("mvcs deleted") or bpy.data.materials.new("mvcs deleted")
    mat.diffuse_color = RED
    mesh.materials.append(mat)
    return over


def clear(context, obj):
    if ATTRIBUTE in obj.data.color_attributes:
        obj.data.color_attributes.remove(obj.data.color_attributes[ATTRIBUTE])
    for o in list(context.scene.objects):
        if o.get(OVERLAY_PROP) == obj.name:
            mesh = o.data
            bpy.data.objects.remove(o)
            if mesh.users == 0:
                bpy.data.meshes.remove(mesh)
