# "Show changes since…": the face colours of the active mesh from a mesh diff in the
# schema of `mvcs diff --json` (docs/json.md), with the current mesh as the diff's b side
# and the older version as its a side, in the palette of mvcs's own pictures
# (core/render/Palette.h: Okabe and Ito's colour-blind-safe set). A face the diff adds is
# bluish green; a face with a moved vertex blue, deeper the farther it moved (relative to
# the largest move, from a floor so that the smallest move shows); a face whose attributes
# changed reddish purple; others grey. Faces the older version had and the current one
# does not come in as a vermillion wire overlay object.
import bpy

from . import obj_io

ATTRIBUTE = "mvcs_changes"
OVERLAY_PROP = "mvcs_changes_of"


def linear(r, g, b):
    """An sRGB colour given in bytes as the scene-linear RGBA a float colour attribute
    holds (rounded to 3 decimals, as tests read them back)."""
    def one(c):
        c /= 255.0
        return round(c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4, 3)
    return (one(r), one(g), one(b), 1.0)


SRGB_GREY, SRGB_MOVED = (190, 190, 190), (0, 114, 178)
ADDED = linear(0, 158, 115)
ATTRIBUTES = linear(204, 121, 167)
GREY = linear(*SRGB_GREY)
DELETED = linear(213, 94, 0)


def moved(t):
    """Blue for a move of t in [0, 1] of the largest move: from 45% of the way from grey
    for the smallest to the full blue for the largest, as core/render's move_color."""
    w = 0.45 + 0.55 * min(max(t, 0.0), 1.0)
    return linear(*[(1 - w) * g + w * m for g, m in zip(SRGB_GREY, SRGB_MOVED)])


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
    return {"added": ADDED, "attribute": ATTRIBUTES, None: GREY}.get(kind) or moved(amount)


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
    over.color = DELETED
    over[OVERLAY_PROP] = obj.name
    mat = bpy.data.materials.get("mvcs deleted") or bpy.data.materials.new("mvcs deleted")
    mat.diffuse_color = DELETED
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
