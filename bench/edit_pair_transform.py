#!/usr/bin/python3
"""Pairs of meshes related by whole-mesh or per-part motions, with the known correspondence (issue 15).

  bench/edit_pair_transform.py IN.(obj|off|ply) OUTDIR KIND SEED [--shared DIR]

KIND: units axis-swap axis-reflect rotate-scale similarity+edit part-rigid bend twist inflate
pose heavy-sculpt. Writes what the shared tools' edit_pair.py writes (OUTDIR/a.obj, OUTDIR/b.obj
with b's vertices and faces shuffled and its corners rotated, OUTDIR/truth.json with kind,
source, vertex_map, face_map and moved) and in truth.json also:
  transform:        the 4x4 row-major matrix M applied to the whole mesh ([x' 1] = M [x 1]) when
                    the kind moves it by a similarity (the first four kinds, and similarity+edit
                    before its edit); else null
  symmetric_ok:     true for the pure whole-mesh similarities: a mirrored correspondence (an a
                    vertex that T carries onto b's vertex) is as good as the recorded one
  part_transforms:  part-rigid only: one 4x4 matrix per connected part of a, and
  part_of_a:        for each vertex of a, the index of its part (-1: used by no face)
Connectivity is kept, except by similarity+edit. part-rigid exits 3 (writing nothing) on a mesh
of one part, so that a bench can list it as skipped.

The shared tools are found at --shared DIR, else $MVCS_SHARED, else ../shared from the repo root.
"""
import argparse, copy, json, os, sys
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
KINDS = ("units", "axis-swap", "axis-reflect", "rotate-scale", "similarity+edit", "part-rigid",
         "bend", "twist", "inflate", "pose", "heavy-sculpt")
SIMILARITIES = ("units", "axis-swap", "axis-reflect", "rotate-scale")
UNIT_FACTORS = (0.01, 0.1, 2.54, 100.0, 1000.0)
NOT_APPLICABLE = 3


def shared_tools(arg):
    root = arg or os.environ.get("MVCS_SHARED") or os.path.join(HERE, "..", "..", "shared")
    tools = os.path.join(root, "tools")
    if not os.path.isfile(os.path.join(tools, "edit_pair.py")):
        sys.exit(f"edit_pair_transform.py: no edit_pair.py in {tools} (give --shared DIR or MVCS_SHARED)")
    sys.path.insert(0, tools)
    import edit_pair
    return edit_pair


# ---- transforms -------------------------------------------------------------------------------
def rotation(axis, angle):
    """Rodrigues: the rotation by angle (radians) about the unit vector axis."""
    x, y, z = axis / np.linalg.norm(axis)
    K = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def homogeneous(A, t):
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = A, t
    return M


def apply(M, V):
    return V @ M[:3, :3].T + M[:3, 3]


def random_axis(rng):
    a = rng.normal(size=3)
    return a / np.linalg.norm(a)


def diagonal(V):
    return float(np.linalg.norm(V.max(0) - V.min(0))) if len(V) else 0.0


def random_offset(rng, size):
    """A translation of the order of size: a random direction, length 0.5..1.5 size."""
    return random_axis(rng) * size * rng.uniform(0.5, 1.5)


def signed_permutations(det):
    """The 3x3 signed permutation matrices of the given determinant."""
    import itertools
    out = []
    for p in itertools.permutations(range(3)):
        for s in itertools.product((1, -1), repeat=3):
            A = np.zeros((3, 3))
            for r in range(3):
                A[r, p[r]] = s[r]
            if round(np.linalg.det(A)) == det and not np.array_equal(A, np.eye(3)):
                out.append(A)
    return out


def units_transform(V, rng, seed):
    s = UNIT_FACTORS[(seed - 1) % len(UNIT_FACTORS)]
    return homogeneous(s * np.eye(3), random_offset(rng, s * diagonal(V)))


def axis_swap_transform(V, rng, seed):
    """Seed 1: Y-up to Z-up (90 deg about x); then the common ones; then the rest of the 23."""
    common = [rotation(np.array([1.0, 0, 0]), np.pi / 2), rotation(np.array([1.0, 0, 0]), -np.pi / 2),
              rotation(np.array([0, 0, 1.0]), np.pi / 2), rotation(np.array([0, 1.0, 0]), np.pi / 2),
              np.array([[0, 0, 1.0], [1, 0, 0], [0, 1, 0]])]
    common = [np.rint(A) for A in common]
    rest = [A for A in signed_permutations(+1) if not any(np.array_equal(A, C) for C in common)]
    choices = common + rest
    return homogeneous(choices[(seed - 1) % len(choices)], np.zeros(3))


def axis_reflect_transform(V, rng, seed):
    """A handedness flip: one axis negated, or two axes swapped."""
    choices = []
    for k in range(3):
        A = np.eye(3); A[k, k] = -1; choices.append(A)
    for i, j in ((1, 2), (0, 1), (0, 2)):
        A = np.eye(3); A[[i, j]] = A[[j, i]]; choices.append(A)
    return homogeneous(choices[(seed - 1) % len(choices)], np.zeros(3))


def rotate_scale_transform(V, rng, seed):
    A = rng.uniform(0.8, 1.25) * rotation(random_axis(rng), np.radians(rng.uniform(20, 60)))
    return homogeneous(A, random_offset(rng, diagonal(V)))


# ---- parts and frames -------------------------------------------------------------------------
def parts(V, F):
    """Vertex-connected components: for each vertex its part (-1 if no face uses it), the count."""
    root = np.arange(len(V))

    def find(x):
        while root[x] != x:
            root[x] = root[root[x]]
            x = root[x]
        return x
    for f in F:
        r = find(f[0])
        for v in f[1:]:
            s = find(v)
            if s != r:
                root[s] = r
    used = sorted({v for f in F for v in f})
    label, part = {}, np.full(len(V), -1)
    for v in used:
        part[v] = label.setdefault(find(v), len(label))
    return part, len(label)


def long_axis(V):
    """The longest bbox axis (unit vector), the two others, the bbox centre and length."""
    lo, hi = V.min(0), V.max(0)
    order = np.argsort(hi - lo)[::-1]
    E = np.eye(3)
    return E[order[0]], E[order[1]], E[order[2]], (lo + hi) / 2, float((hi - lo)[order[0]])


def perpendicular(rng, e):
    """A random unit vector perpendicular to unit vector e."""
    a = random_axis(rng)
    a -= a.dot(e) * e
    return a / np.linalg.norm(a)


# ---- deformations (connectivity kept) -----------------------------------------------------------
def part_rigid(V, F, rng):
    part, n = parts(V, F)
    V2, mats = V.copy(), []
    for k in range(n):
        idx = np.nonzero(part == k)[0]
        c = V[idx].mean(0)
        R = rotation(random_axis(rng), np.radians(rng.uniform(10, 90)))
        M = homogeneous(R, c - R @ c + random_offset(rng, max(diagonal(V[idx]), 1e-12)))
        V2[idx] = apply(M, V[idx])
        mats.append(M)
    return V2, part, mats


def bend(V, rng):
    """Bends the long axis into an arc of 30..90 deg about an axis perpendicular to it."""
    el, e1, e2, c, length = long_axis(V)
    eb = perpendicular(rng, el)
    theta = np.radians(rng.uniform(30, 90))
    R = length / theta
    P = V - c
    s, u = P @ el, P @ eb
    w = P - np.outer(s, el) - np.outer(u, eb)
    phi = s / R
    return c + np.outer((R - u) * np.sin(phi), el) + np.outer(R - (R - u) * np.cos(phi), eb) + w


def twist(V, rng):
    """Twists 45..180 deg over the length, about the long axis through the bbox centre."""
    el, e1, e2, c, length = long_axis(V)
    theta = np.radians(rng.uniform(45, 180)) * (1 if rng.random() < 0.5 else -1)
    P = V - c
    phi = theta * (P @ el) / length
    a, b = P @ e1, P @ e2
    return (c + np.outer(P @ el, el) + np.outer(a * np.cos(phi) - b * np.sin(phi), e1)
            + np.outer(a * np.sin(phi) + b * np.cos(phi), e2))


def inflate(V, F, rng, ep):
    return V + rng.uniform(0.02, 0.05) * diagonal(V) * ep.vertex_normals(V, F)


def smoothstep(x):
    x = np.clip(x, 0, 1)
    return x * x * (3 - 2 * x)


def pose(V, rng):
    """A limb pose: beyond a plane across the long axis at 60..80% of its length, a turn of
    30..60 deg about an axis in the plane, its angle blended smoothly over +-10% of the length."""
    el, e1, e2, c, length = long_axis(V)
    if rng.random() < 0.5:
        el = -el  # which end is the limb
    s = (V - c) @ el
    sp = -length / 2 + rng.uniform(0.6, 0.8) * length
    band = 0.1 * length
    near = np.abs(s - sp) < band
    m = V[near].mean(0) if near.any() else c
    joint = m - ((m - c).dot(el) - sp) * el  # in the plane, amid the vertices that cross it
    k = perpendicular(rng, el)
    angle = np.radians(rng.uniform(30, 60)) * smoothstep((s - (sp - band)) / (2 * band))
    turn = angle > 0  # the rest stays bit for bit where it was
    P, a = V[turn] - joint, angle[turn][:, None]
    out = V.copy()
    out[turn] = joint + P * np.cos(a) + np.cross(k, P) * np.sin(a) + np.outer(P @ k, k) * (1 - np.cos(a))
    return out


def heavy_sculpt(V, F, rng, ep):
    """edit_pair.py's sculpt with the radius that holds half the (used) vertices, h = 0.25 R."""
    used = sorted({v for f in F for v in f})
    c = V[used[rng.integers(len(used))]]
    d = np.linalg.norm(V - c, axis=1)
    R = float(np.median(d[used]))
    w = np.clip(1 - (d / R) ** 2, 0, None) ** 2
    h = 0.25 * R * (1 if rng.random() < 0.5 else -1)
    return V + (h * w)[:, None] * ep.vertex_normals(V, F)


MAX_EXTRUDED_FACES = 6000


def small_region(V, F, rng, ep, edit):
    """edit_pair.py's region size for the edit, shrunk until an extrusion lifts at most
    MAX_EXTRUDED_FACES faces: its rim search takes time quadratic in the region (an 8% region of
    derived_ogre_subdiv1.obj can hold 200k faces and take hours)."""
    frac = edit.__defaults__[0]
    if edit is not ep.extrude:
        return frac
    while frac > 1e-4:
        probe = copy.deepcopy(rng)  # the same centre as the edit will draw
        if len(ep.region(V, F, probe, frac)[0]) <= MAX_EXTRUDED_FACES:
            break
        frac *= 0.8
    return frac


# ---- the pair ---------------------------------------------------------------------------------
def make(kind, V, F, rng, seed, ep):
    """b before shuffling: V2, F2, vertex_map, face_map, and the truth's extra fields."""
    ident_v, ident_f = list(range(len(V))), list(range(len(F)))
    extra = {"transform": None}
    if kind in SIMILARITIES or kind == "similarity+edit":
        pick = {"units": units_transform, "axis-swap": axis_swap_transform,
                "axis-reflect": axis_reflect_transform}.get(kind, rotate_scale_transform)
        M = pick(V, rng, seed)
        extra["transform"] = M.tolist()
        V2 = apply(M, V)
        if kind == "similarity+edit":
            edit = ep.delete if rng.random() < 0.5 else ep.extrude
            extra["edit"] = edit.__name__
            V2, F2, vmap, fmap = edit(V2, F, rng, small_region(V2, F, rng, ep, edit))
            return V2, F2, vmap, fmap, extra
        extra["symmetric_ok"] = True
        return V2, [list(f) for f in F], ident_v, ident_f, extra
    if kind == "part-rigid":
        V2, part, mats = part_rigid(V, F, rng)
        extra.update(part_transforms=[M.tolist() for M in mats], part_of_a=part.tolist())
    elif kind == "bend":
        V2 = bend(V, rng)
    elif kind == "twist":
        V2 = twist(V, rng)
    elif kind == "inflate":
        V2 = inflate(V, F, rng, ep)
    elif kind == "pose":
        V2 = pose(V, rng)
    else:
        V2 = heavy_sculpt(V, F, rng, ep)
    return V2, [list(f) for f in F], ident_v, ident_f, extra


def shuffled(V, V2, F2, vmap, fmap, rng):
    """b's vertex and face order shuffled and each face's corners rotated, as edit_pair.py does."""
    pv = rng.permutation(len(V2))
    inv = np.empty_like(pv); inv[pv] = np.arange(len(pv))
    Vb, Fb = V2[pv], []
    for i in rng.permutation(len(F2)):
        f = [int(inv[v]) for v in F2[i]]
        s = int(rng.integers(len(f)))
        Fb.append((f[s:] + f[:s], int(fmap[i])))
    vmap_b = [int(vmap[pv[k]]) for k in range(len(pv))]
    moved = [k for k in range(len(Vb)) if vmap_b[k] >= 0 and not np.array_equal(Vb[k], V[vmap_b[k]])]
    return Vb, [f for f, _ in Fb], vmap_b, [m for _, m in Fb], moved


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("input"); ap.add_argument("outdir")
    ap.add_argument("kind", choices=KINDS); ap.add_argument("seed", type=int)
    ap.add_argument("--shared", help="the shared folder (holds tools/edit_pair.py)")
    args = ap.parse_args()
    ep = shared_tools(args.shared)
    rng = np.random.default_rng(args.seed)
    V, F = ep.read_obj(args.input)
    if not F:
        sys.exit(f"edit_pair_transform.py: {args.input}: no faces")
    if args.kind == "part-rigid" and parts(V, F)[1] < 2:
        print(f"part-rigid does not apply: {os.path.basename(args.input)} has one connected part")
        sys.exit(NOT_APPLICABLE)
    V2, F2, vmap, fmap, extra = make(args.kind, V, F, rng, args.seed, ep)
    Vb, Fb, vmap_b, fmap_b, moved = shuffled(V, V2, F2, vmap, fmap, rng)
    os.makedirs(args.outdir, exist_ok=True)
    ep.write_obj(os.path.join(args.outdir, "a.obj"), V, F)
    ep.write_obj(os.path.join(args.outdir, "b.obj"), Vb, Fb)
    truth = {"kind": args.kind, "source": os.path.basename(args.input), "vertex_map": vmap_b,
             "face_map": fmap_b, "moved": moved, "symmetric_ok": False}
    truth.update(extra)
    with open(os.path.join(args.outdir, "truth.json"), "w") as f:
        json.dump(truth, f)
    print(args.kind, "a:", len(V), "v", len(F), "f;  b:", len(Vb), "v", len(Fb), "f;",
          sum(1 for x in fmap_b if x < 0), "new faces,", len(moved), "moved vertices")


if __name__ == "__main__":
    main()
