#!/usr/bin/env python3
"""Writes miura_8x8.obj: a folded Miura-ori sheet of 8 x 8 parallelogram panels (81 vertices,
64 quads), the size and layout of MERLIN2's freeform example GMiura_FreeformOri.obj, which is not
redistributable here. Geometry (Schenk & Guest 2013): panel sides a, b, sector angle gamma, fold
parameter theta; every panel is planar. Vertex (i, j), i along x (0..8), j along y (0..8), is
OBJ vertex 1 + i * 9 + j (column-major, as MERLIN2's ConfigMiura numbers them); faces are
counter-clockwise seen from +z.
    python3 make_miura_obj.py > miura_8x8.obj
"""
import math

a, b, gamma, theta = 10.0, 10.0, math.radians(60), math.radians(30)
nx = ny = 8
h = a * math.sin(theta) * math.sin(gamma)
s = b * math.cos(gamma) * math.tan(theta) / math.sqrt(1 + math.cos(gamma) ** 2 * math.tan(theta) ** 2)
l = a * math.sqrt(1 - math.sin(gamma) ** 2 * math.sin(theta) ** 2)
v = b / math.sqrt(1 + math.cos(gamma) ** 2 * math.tan(theta) ** 2)

print("# A folded Miura-ori, 8 x 8 panels (tests/data/obj/make_miura_obj.py)")
for i in range(nx + 1):
    for j in range(ny + 1):
        x = s * i
        y = l * j + (v if i % 2 else 0.0)
        z = h if j % 2 else 0.0
        print("v %.15g %.15g %.15g" % (x, y, z))
print("# %d vertices" % ((nx + 1) * (ny + 1)))
for j in range(ny):
    for i in range(nx):
        n1 = i * (ny + 1) + j + 1
        n2 = (i + 1) * (ny + 1) + j + 1
        print("f %d %d %d %d" % (n1, n2, n2 + 1, n1 + 1))
print("# %d faces" % (nx * ny))
