# workflows/three-crease.yaml on the 3D bar-and-hinge model: the half structure (symmetric: true)
# as a thin strip of panels (width 0.02) whose joint-2 crease line is pushed down by 22, with the
# same design and stage-1 stiffnesses (K_b = 1.2, K_spr1 = K_spr2 = 0.8). The panel bars carry the
# planar bar stiffness (long edges and diagonal share it: k = K_b / (2 + cos^2 a), cos^2 a = 64 /
# 64.0004 for l = 8, width 0.02), the creases carry K_spr per strip (k = K_spr / width per unit
# length), the bending hinges keep the panels flat. The planar half's symmetry supports become:
# the auxiliary node fixed, joint 2's crease line held on the symmetry plane (x), every crease
# line held in its plane (y). Expected: the planar energy and reaction along the path
# (tests/regression/three_crease_3d_test.cpp; the 3D reaction is per unit of the prescribed vector
# of both joint-2 nodes: multiply by sqrt(2) for the planar one).
name: three-crease-3d
pattern:
  name: three-crease-3d
  params: {theta10: 0.5236, theta20: 0.6236, l1: 8.0, l2: 8.0, symmetric: true, width: 0.02}
materials:
  bar:     {law: linear-bar, k: 0.40000083}    # K_b = 1.2: 1.2 / (2 + cos^2 a)
  spring1: {law: linear-spring, k: 40.0}       # K_spr1 = 0.8: 0.8 / 0.02
  spring2: {law: linear-spring, k: 40.0}       # K_spr2 = 0.8: 0.8 / 0.02
  bend:    {law: linear-spring, k: 400.0}      # keeps the panels flat
supports:
  - {nodes: supports, fix: [x, y, z]}
  - {nodes: auxiliary, fix: [x, y, z]}
  - {nodes: joint2, fix: [x, y]}               # symmetry: joint 2 stays on the axis
  - {nodes: joint1, fix: [y]}
displacements:
  - nodes: joint2                              # joint 2 moves down by u = 22
    value: {z: -22.0}
analysis:
  increments: 220
  stability: true
  newton: {residual_tolerance: 1.0e-12}
output:
  dir: out/three-crease-3d
  png: {every: 20, width: 800, height: 600, color_by: bar_strain}
