#!/usr/bin/env python3
# Makes a sculpting session on one dense OBJ: VERSIONS files OUT/0000.obj ... where each
# version is the one before with one "stroke": the STROKE vertices nearest a random
# vertex moved by up to SIZE (uniformly, along a random direction per stroke), everything
# else byte for byte as it was. Seeded: the same arguments make the same files.
#
#   bench/stroke_session.py MESH.obj OUT VERSIONS [SEED] [STROKE] [SIZE]
#     defaults: SEED 1, STROKE 200 vertices, SIZE 0.002 (the mesh's units)
import math, os, random, sys

mesh, out, versions = sys.argv[1], sys.argv[2], int(sys.argv[3])
seed = int(sys.argv[4]) if len(sys.argv) > 4 else 1
stroke = int(sys.argv[5]) if len(sys.argv) > 5 else 200
size = float(sys.argv[6]) if len(sys.argv) > 6 else 0.002
rng = random.Random(seed)
lines = open(mesh).read().split("\n")
vline = [i for i, l in enumerate(lines) if l.startswith("v ")]
pos = [list(map(float, lines[i].split()[1:4])) for i in vline]
# The file's own precision: the decimals of its first vertex's x.
first = lines[vline[0]].split()[1]
decimals = len(first.split(".")[1]) if "." in first else 6
# A coarse grid for nearest-vertex queries.
lo = [min(p[k] for p in pos) for k in range(3)]
hi = [max(p[k] for p in pos) for k in range(3)]
cell = max(hi[k] - lo[k] for k in range(3)) / 64 or 1
grid = {}
for v, p in enumerate(pos):
    grid.setdefault(tuple(int((p[k] - lo[k]) / cell) for k in range(3)), []).append(v)


def nearest(c, n):
    key = tuple(int((c[k] - lo[k]) / cell) for k in range(3))
    for r in range(1, 65):
        found = [v for dx in range(-r, r + 1) for dy in range(-r, r + 1) for dz in range(-r, r + 1)
                 for v in grid.get((key[0] + dx, key[1] + dy, key[2] + dz), [])]
        if len(found) >= n:
            found.sort(key=lambda v: sum((pos[v][k] - c[k]) ** 2 for k in range(3)))
            return found[:n]
    return sorted(range(len(pos)), key=lambda v: sum((pos[v][k] - c[k]) ** 2 for k in range(3)))[:n]


os.makedirs(out, exist_ok=True)
fmt = "v " + " ".join(["%." + str(decimals) + "f"] * 3)
for n in range(versions):
    if n:
        centre = pos[rng.randrange(len(pos))]
        d = [rng.gauss(0, 1) for _ in range(3)]
        norm = math.sqrt(sum(x * x for x in d)) or 1
        for v in nearest(centre, stroke):
            t = rng.uniform(0, size) / norm
            pos[v] = [pos[v][k] + d[k] * t for k in range(3)]
            rest = lines[vline[v]].split()[4:]  # vertex colours, if any
            lines[vline[v]] = " ".join([fmt % tuple(pos[v])] + rest)
    with open(os.path.join(out, "%04d.obj" % n), "w") as f:
        f.write("\n".join(lines))
