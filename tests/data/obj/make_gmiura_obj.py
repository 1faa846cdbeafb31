#!/usr/bin/env python3
"""Writes gmiura_freeform.obj: a freeform generalised Miura-ori standing in for MERLIN2's example
GMiura_FreeformOri.obj (an output of Tachi's Freeform Origami, distributed with MERLIN2 without a
licence, so not redistributed here). Same topology and about its size: 81 vertices, 64 planar
quads, 92 x 120 x 33 (MERLIN2's: 84 x 110 x 47), folds 14 long on average (15); vertex ids
scrambled as Freeform Origami writes them; the same file syntax (v, vt, f v/vt, #e comments).

Geometry: a Miura-ori is the translational net P(i, j) = A(i) + B(j) of two zig-zag polylines;
here A and B have varying steps and lie on arcs, so every panel is a planar parallelogram of its
own shape, and a projective map (which keeps panels planar) turns them into general planar quads.

The support and load vertices of the workflow (workflows/merlin2-gmiura.yaml), in the roles of
MERLIN2's GMiura_pointload.m (its vertices 8, 2 and 59), are printed as comments: two on the edge
y = min (one held in x, y, z, one in y, z) and the loaded one in the middle of the edge y = max.
    python3 make_gmiura_obj.py > gmiura_freeform.obj
"""
import math

n = 8  # panels per side

# A(i): the zig-zag along x (steps s_i, alternate offset v in y, an arc in z).
ax, ay, az = [0.0], [], []
for i in range(1, n + 1):
    ax.append(ax[-1] + 10.5 * (1 + 0.15 * math.sin(1.7 * i)))
for i in range(n + 1):
    ay.append((4.5 * (1 + 0.1 * math.cos(i))) if i % 2 else 0.0)
    az.append(-0.008 * (ax[i] - ax[-1] / 2) ** 2)
# B(j): the zig-zag along y (steps l_j, alternate rise h in z, an arc in z).
by, bz = [0.0], []
for j in range(1, n + 1):
    by.append(by[-1] + 13.7 * (1 + 0.1 * math.cos(1.3 * j)))
for j in range(n + 1):
    bz.append((9.0 * (1 + 0.2 * math.sin(j))) if j % 2 else 0.0)
    bz[-1] += 0.004 * (by[j] - by[-1] / 2) ** 2


def place(i, j):
    x, y, z = ax[i] - ax[-1] / 2, ay[i] + by[j] - by[-1] / 2, az[i] + bz[j]
    w = 1 + 0.0015 * x - 0.001 * y + 0.002 * z  # projective: panels stay planar
    return ((x + 0.05 * y) / w, y / w, z / w)


# Freeform Origami numbers vertices in no grid order: a fixed scramble of the grid ids.
grid = [(i, j) for i in range(n + 1) for j in range(n + 1)]
order = sorted(range(len(grid)), key=lambda g: (g * 37 + 11) % 83)
obj_id = {grid[g]: k + 1 for k, g in enumerate(order)}

print("# A freeform generalised Miura-ori (tests/data/obj/make_gmiura_obj.py), in the style of an")
print("# output from Freeform Origami, like MERLIN2's GMiura_FreeformOri.obj")
print("# roles: held-xyz vertex %d, held-yz vertex %d, pushed vertex %d"
      % (obj_id[(6, 0)], obj_id[(2, 0)], obj_id[(4, n)]))
for g in order:
    print("v %.17g %.17g %.17g" % place(*grid[g]))
print("# %d vertices" % len(grid))
for g in order:
    i, j = grid[g]
    print("vt %.17g %.17g " % (ax[i], by[j]))
print("# %d tex vertices" % len(grid))
for j in range(n):
    for i in range(n):
        f = [obj_id[(i, j)], obj_id[(i + 1, j)], obj_id[(i + 1, j + 1)], obj_id[(i, j + 1)]]
        print("f " + " ".join("%d/%d" % (v, v) for v in f))
print("# %d faces" % (n * n))
for j in range(n + 1):
    for i in range(n):
        print("#e %d %d 0 0 0" % (obj_id[(i, j)], obj_id[(i + 1, j)]))
