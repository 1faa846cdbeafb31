#!/usr/bin/env python3
"""Writes square_twist_flat.fold and square_twist_folded.fold (tests/unit/patterns/fold_file_test.cpp).

Square twist on the sheet [-2, 2]^2: central square [-0.5, 0.5]^2, four pleats whose creases
leave the central square's corners at 20 degrees to the sides' normals (flat-foldable:
Kawasaki holds at the four interior vertices), four corner panels. Assignment of the
flat-folded twist: central square V, each pleat one M and one V crease (Maekawa: 3 V, 1 M).

The folded file has the flat file's x, y and heights z that are linear on every panel
(a "lifting": every panel stays exactly planar). A square twist has no rigid folding
motion and its flat-folded assignment is not liftable, so this 3D state is not an
isometric folding of the flat sheet (the folded file is its own rest state) and its
assignment differs: pleats 0 and 2 keep one M and one V crease, pleats 1 and 3 and the
central square are valleys. edges_foldAngle is computed here from the face normals
(FOLD: + valley, - mountain) and the assignments from those signs.
Run: python3 make_square_twist.py (in this folder).
"""
import json
import math

A, L, ALPHA = 0.5, 2.0, math.radians(20.0)
# Pleat slopes of the folded frame (a lifting with the flat frame's x, y; see below).
LAMBDA = [0.2, 0.04, 0.2, 0.04]


def add(p, q): return [p[0] + q[0], p[1] + q[1], p[2] + q[2]]
def sub(p, q): return [p[0] - q[0], p[1] - q[1], p[2] - q[2]]
def mul(s, p): return [s * p[0], s * p[1], s * p[2]]
def dot(p, q): return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]
def cross(p, q): return [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]]
def norm(p): return math.sqrt(dot(p, p))
def unit(p): return mul(1 / norm(p), p)


def rotate(p, o, axis, ang):  # Rodrigues: p about the line through o along axis
    k = unit(axis)
    v = sub(p, o)
    r = add(add(mul(math.cos(ang), v), mul(math.sin(ang), cross(k, v))), mul(dot(k, v) * (1 - math.cos(ang)), k))
    return add(o, r)


def hit(o, d):  # ray o + t d, t > 0, with the sheet boundary |x| = L or |y| = L
    ts = []
    for c in (0, 1):
        for s in (-L, L):
            if abs(d[c]) > 1e-15:
                t = (s - o[c]) / d[c]
                q = [o[0] + t * d[0], o[1] + t * d[1], 0.0]
                if t > 0 and abs(q[1 - c]) <= L + 1e-12:
                    ts.append(t)
    t = min(ts)
    return [o[0] + t * d[0], o[1] + t * d[1], 0.0]


c = [[-A, -A, 0.0], [A, -A, 0.0], [A, A, 0.0], [-A, A, 0.0]]
ca, sa = math.cos(ALPHA), math.sin(ALPHA)
R = lambda v: [ca * v[0] - sa * v[1], sa * v[0] + ca * v[1], 0.0]
verts = [list(p) for p in c]
ha, hb = {}, {}
for i in range(4):  # pleat i: rays from c[i+1] (a) and c[i+2] (b) along R(side i)
    d = R(sub(c[(i + 1) % 4], c[i]))
    ha[i] = len(verts); verts.append(hit(c[(i + 1) % 4], d))
    hb[i] = len(verts); verts.append(hit(c[(i + 2) % 4], d))
corner = {}
for j in range(4):
    corner[j] = len(verts); verts.append([L * math.copysign(1, c[j][0]), L * math.copysign(1, c[j][1]), 0.0])

faces = [[0, 1, 2, 3]]
for i in range(4):
    faces.append([(i + 1) % 4, ha[i], hb[i], (i + 2) % 4])
for i in range(4):  # corner panel at c[i+1], between pleat i-1 (b ray) and pleat i (a ray)
    j = (i + 1) % 4
    faces.append([j, hb[(i - 1) % 4], corner[j], ha[i]])

# Edges: central square, pleat creases, sheet boundary (walk the faces).
edges, asg = [], []
def add_edge(a, b, s):
    edges.append([a, b]); asg.append(s)
for k in range(4):
    add_edge(k, (k + 1) % 4, "V")
for i in range(4):
    add_edge((i + 1) % 4, ha[i], "M")
    add_edge((i + 2) % 4, hb[i], "V")
uses = {}
for f, fv in enumerate(faces):
    for k in range(len(fv)):
        key = tuple(sorted((fv[k], fv[(k + 1) % len(fv)])))
        uses.setdefault(key, []).append(f)
for f, fv in enumerate(faces):
    for k in range(len(fv)):
        a, b = fv[k], fv[(k + 1) % len(fv)]
        if len(uses[tuple(sorted((a, b)))]) == 1:
            add_edge(a, b, "B")
assert len(edges) == len(uses)


def write(name, data):
    with open(name, "w") as out:
        out.write("{\n")
        items = list(data.items())
        for n, (k, v) in enumerate(items):
            if isinstance(v, list) and v and isinstance(v[0], list):
                body = ",\n    ".join(json.dumps(x) for x in v)
                out.write('  "%s": [\n    %s\n  ]' % (k, body))
            else:
                out.write('  "%s": %s' % (k, json.dumps(v)))
            out.write(",\n" if n + 1 < len(items) else "\n")
        out.write("}\n")


flat2d = [[round(p[0], 17), round(p[1], 17)] for p in verts]
write("square_twist_flat.fold", {
    "file_spec": 1.1, "file_creator": "make_square_twist.py", "file_classes": ["singleModel"],
    "frame_title": "square twist, 20 degree twist, flat", "frame_classes": ["creasePattern"],
    "frame_attributes": ["2D"],
    "vertices_coords": flat2d, "faces_vertices": faces, "edges_vertices": edges,
    "edges_assignment": asg, "edges_foldAngle": [0.0] * len(edges)})

# Folded: a lifting z(x, y) of the flat pattern, linear on every panel (so panels stay
# planar): the central square stays at z = 0, pleat i rises with slope LAMBDA[i] away from
# its central edge, and each corner panel is the plane through its corner of the central
# square and the two pleat creases bounding it.
fold = [list(p) for p in verts]
out_n = []
for k in range(4):  # outward normal of central side k (c_k -> c_k+1)
    s_ = unit(sub(c[(k + 1) % 4], c[k]))
    out_n.append([s_[1], -s_[0], 0.0])
for i in range(4):
    for v in (ha[i], hb[i]):
        fold[v][2] = LAMBDA[i] * dot(sub(verts[v], c[(i + 1) % 4]), out_n[(i + 1) % 4])
for i in range(4):
    j = (i + 1) % 4
    o, pa, pb = verts[j], fold[ha[i]], fold[hb[(i - 1) % 4]]
    da, db = sub(pa, o), sub(pb, o)
    det = da[0] * db[1] - da[1] * db[0]
    gx = (pa[2] * db[1] - da[1] * pb[2]) / det
    gy = (da[0] * pb[2] - pa[2] * db[0]) / det
    k = corner[j]
    fold[k][2] = gx * (verts[k][0] - o[0]) + gy * (verts[k][1] - o[1])


def newell(fv, X):
    n = [0.0, 0.0, 0.0]
    for k in range(len(fv)):
        n = add(n, cross(X[fv[k]], X[fv[(k + 1) % len(fv)]]))
    return unit(n)


for fv in faces:  # planarity
    n = newell(fv, fold)
    for v in fv:
        assert abs(dot(n, sub(fold[v], fold[fv[0]]))) < 1e-14, fv

angles, fasg = [], []
for (a, b), s in zip(edges, asg):
    fs = uses[tuple(sorted((a, b)))]
    if len(fs) == 1:
        angles.append(0.0); fasg.append("B"); continue
    # Left face: traverses a -> b.
    f0, f1 = fs
    fv0 = faces[f0]
    k = fv0.index(a)
    if fv0[(k + 1) % len(fv0)] != b:
        f0, f1 = f1, f0
    n0, n1 = newell(faces[f0], fold), newell(faces[f1], fold)
    e = unit(sub(fold[b], fold[a]))
    # Signed rotation from n0 to n1 about e; FOLD valley (+) when the right face turns
    # towards n0's side, i.e. the rotation about a -> b is negative.
    ang = math.atan2(dot(cross(n0, n1), e), dot(n0, n1))
    phi = -math.degrees(ang)
    w = next(v for v in faces[f1] if v not in (a, b))
    assert (dot(sub(fold[w], fold[a]), n0) > 0) == (phi > 0), (a, b)
    angles.append(phi)
    fasg.append("V" if phi > 0 else "M")
print("flat assignment  ", "".join(asg))
print("folded assignment", "".join(fasg))
print("fold angles", [round(x, 3) for x in angles[:12]])
write("square_twist_folded.fold", {
    "file_spec": 1.1, "file_creator": "make_square_twist.py", "file_classes": ["singleModel"],
    "frame_title": "square twist, lifted a bit (planar panels)", "frame_classes": ["foldedForm"],
    "frame_attributes": ["3D"],
    "vertices_coords": fold, "faces_vertices": faces,
    "edges_vertices": edges, "edges_assignment": fasg, "edges_foldAngle": angles})
