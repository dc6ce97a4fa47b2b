# OBJ text for meshes, written and read by the add-on itself rather than by Blender's
# exporter: the file must keep Blender's vertex order, polygon order and each polygon's
# loop order (n-gons stay n-gons), and must not apply modifiers or the object transform,
# so that a version read back gives the very mesh that was committed.
#
# Coordinates are the mesh's own (object-local, Blender's Z up). Numbers are written in
# the shortest decimal that reads back to the same 32-bit float Blender stores, so a
# file that came from elsewhere with short decimals (%.6f) keeps its values when the
# add-on reads and writes it again. Not stored: normals (Blender recomputes them), shape
# keys, vertex groups (skin weights), modifiers, materials, loose edges.
import struct

_F32 = struct.Struct("<f")


def _f32(x):
    return _F32.unpack(_F32.pack(x))[0]


def format_float(x):
    """Shortest '%g' text that reads back (as a 32-bit float) to the float32 value x."""
    x = _f32(x)
    if x == 0.0:
        return "0"
    for p in range(6, 10):
        s = "%.*g" % (p, x)
        if _f32(float(s)) == x:
            return s
    return repr(x)


def obj_text(positions, faces, corner_uvs=None):
    """OBJ text: v per position, vt per distinct corner UV, f per face (1-based, in order).
    positions: [(x, y, z)]; faces: [[vertex, ...]]; corner_uvs: None or, in step with
    the faces' corners, [(u, v)] for all corners of all faces."""
    fmt = format_float
    out = ["# mvcs Blender add-on: vertex, polygon and loop order as in Blender\n"]
    out.extend("v %s %s %s\n" % (fmt(c[0]), fmt(c[1]), fmt(c[2])) for c in positions)
    uv_index = None
    if corner_uvs is not None:
        seen, uv_index = {}, []
        for u, v in corner_uvs:
            key = (fmt(u), fmt(v))
            i = seen.get(key)
            if i is None:
                i = seen[key] = len(seen) + 1
                out.append("vt %s %s\n" % key)
            uv_index.append(i)
    k = 0
    for f in faces:
        if uv_index is None:
            out.append("f " + " ".join(str(v + 1) for v in f) + "\n")
        else:
            out.append("f " + " ".join("%d/%d" % (v + 1, uv_index[k + c]) for c, v in enumerate(f)) + "\n")
        k += len(f)
    return "".join(out)


def mesh_arrays(mesh):
    """Positions, faces (loop order) and corner UVs (active layer, or None) of a Mesh."""
    co = [0.0] * (3 * len(mesh.vertices))
    mesh.vertices.foreach_get("co", co)
    positions = [(co[i], co[i + 1], co[i + 2]) for i in range(0, len(co), 3)]
    loops = [0] * len(mesh.loops)
    mesh.loops.foreach_get("vertex_index", loops)
    faces = [loops[p.loop_start:p.loop_start + p.loop_total] for p in mesh.polygons]
    uvs = None
    layer = mesh.uv_layers.active
    if layer is not None and len(mesh.loops) and len(layer.data) == len(mesh.loops):
        flat = [0.0] * (2 * len(mesh.loops))
        layer.data.foreach_get("uv", flat)
        uvs = [(flat[i], flat[i + 1]) for i in range(0, len(flat), 2)]
    return positions, faces, uvs


def bmesh_arrays(bm):
    """The same from an edit-mode BMesh (Blender 3.4 keeps edit-mode UVs only there), in
    the order leaving edit mode writes the Mesh: vertices and faces as iterated."""
    bm.verts.index_update()
    positions = [tuple(v.co) for v in bm.verts]
    faces = [[l.vert.index for l in f.loops] for f in bm.faces]
    layer = bm.loops.layers.uv.active
    uvs = None
    if layer is not None and len(bm.faces):
        uvs = [tuple(l[layer].uv) for f in bm.faces for l in f.loops]
    return positions, faces, uvs


class ObjError(Exception):
    pass


class ObjMesh:
    """A parsed OBJ: positions, faces (0-based vertex lists), per-face corner UVs (or
    None), and for each face the group ('g') it was in ("" before any)."""

    def __init__(self):
        self.vertices = []
        self.faces = []
        self.face_uvs = []
        self.face_groups = []
        self.uvs = []


def _index(token, count, what, path, line_no):
    try:
        i = int(token)
    except ValueError:
        raise ObjError("%s:%d: '%s' is not a %s index" % (path, line_no, token, what))
    if i < 0:
        i = count + i
    else:
        i -= 1
    if not 0 <= i < count:
        raise ObjError("%s:%d: %s index %s is out of range" % (path, line_no, what, token))
    return i


def parse_obj(text, path="<obj>"):
    m = ObjMesh()
    group = ""
    for line_no, raw in enumerate(text.splitlines(), 1):
        parts = raw.split()
        if not parts or parts[0].startswith("#"):
            continue
        key = parts[0]
        try:
            if key == "v":
                m.vertices.append((float(parts[1]), float(parts[2]), float(parts[3])))
            elif key == "vt":
                m.uvs.append((float(parts[1]), float(parts[2]) if len(parts) > 2 else 0.0))
        except (IndexError, ValueError):
            raise ObjError("%s:%d: bad '%s' line" % (path, line_no, key))
        if key == "g":
            group = " ".join(parts[1:])
        elif key == "f":
            if len(parts) < 4:
                raise ObjError("%s:%d: a face needs three corners" % (path, line_no))
            verts, uvs = [], []
            for corner in parts[1:]:
                fields = corner.split("/")
                verts.append(_index(fields[0], len(m.vertices), "vertex", path, line_no))
                if len(fields) > 1 and fields[1]:
                    uvs.append(_index(fields[1], len(m.uvs), "texture", path, line_no))
            m.faces.append(verts)
            m.face_uvs.append(uvs if len(uvs) == len(verts) else None)
            m.face_groups.append(group)
    return m


def same_mesh(obj_mesh, positions, faces, corner_uvs):
    """Whether a parsed OBJ holds these arrays (as mesh_arrays gives them): the same
    positions (as 32-bit floats), faces (vertex lists in loop order) and corner UVs, in
    the same order."""
    if obj_mesh.faces != faces or len(obj_mesh.vertices) != len(positions):
        return False
    if any(tuple(_f32(x) for x in p) != tuple(q) for p, q in zip(obj_mesh.vertices, positions)):
        return False
    if not faces:
        return True
    has_uvs = all(u is not None for u in obj_mesh.face_uvs)
    if corner_uvs is None or not has_uvs:
        return corner_uvs is None and not has_uvs
    file_uvs = (obj_mesh.uvs[t] for f in obj_mesh.face_uvs for t in f)
    return all((_f32(a[0]), _f32(a[1])) == tuple(b) for a, b in zip(file_uvs, corner_uvs))


def read_obj(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return parse_obj(f.read(), path)


def build_mesh(bpy, name, obj_mesh, faces=None):
    """A new bpy Mesh from an ObjMesh, vertices and faces in file order. With `faces`
    (indices into obj_mesh.faces) only those faces and the vertices they use, in order."""
    if faces is None:
        verts = obj_mesh.vertices
        polys = obj_mesh.faces
        chosen = range(len(obj_mesh.faces))
    else:
        used = sorted({v for f in faces for v in obj_mesh.faces[f]})
        remap = {v: i for i, v in enumerate(used)}
        verts = [obj_mesh.vertices[v] for v in used]
        polys = [[remap[v] for v in obj_mesh.faces[f]] for f in faces]
        chosen = faces
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata(verts, [], polys)
    face_uvs = [obj_mesh.face_uvs[f] for f in chosen]
    if polys and all(u is not None for u in face_uvs):
        layer = mesh.uv_layers.new(name="UVMap")
        k = 0
        for uvs in face_uvs:
            for t in uvs:
                layer.data[k].uv = obj_mesh.uvs[t]
                k += 1
    mesh.update()
    return mesh
