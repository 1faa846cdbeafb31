# The one-crease optimization of workflows/one-crease.yaml on the 3D bar-and-hinge model: a thin
# strip of two panels (width 0.02) whose crease is pushed down by 1.5. The panel bars carry the
# planar bar stiffness K_b = 1 (long edges and diagonal share it: k = K_b / (2 + cos^2 a), with a
# the diagonal's angle), the crease carries K_spr = 0.025 per strip (k = K_spr / width per unit
# length). Expected: the planar optimum h0* = 0.7396 (docs/paper-comparison.md gives the measured
# difference between the two models).
name: one-crease-3d
pattern:
  name: one-crease-3d
  params: {l0: 2.0, h0: 1.0, width: 0.02}
model: {panels: N4B5, bend_rest: flat}
materials:
  bar:  {law: linear-bar, k: 0.33335}          # 1 / (2 + cos^2 a), cos^2 a = 4 / 4.0004
  fold: {law: linear-spring, k: 1.25}          # 0.025 / 0.02
  bend: {law: linear-spring, k: 10.0}          # keeps the panels flat
supports:
  - {nodes: supports, fix: [x, y, z]}
  - {nodes: crease, fix: [y]}
displacements:
  - {nodes: crease, value: {z: -1.5}}
analysis:
  increments: 60
  newton: {residual_tolerance: 1.0e-12}
objective: stored-energy
design:
  - {param: h0, lower: 0.01, upper: 1.99}
optimizer:
  algorithm: LD_MMA
  xtol_rel: 1.0e-10
  optimality_tolerance: 1.0e-10
  max_evaluations: 100
output:
  dir: out/one-crease-3d
  png: {every: 10, color_by: strain_energy_density}
