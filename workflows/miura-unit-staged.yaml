# The paper's Section 4.3: shape optimization of a Miura-ori unit (Wang & Liu, Fig. 10-12).
# The centre node (node 5 in the paper, id 4 here) is pushed down through the plane; the design
# variables are its undeformed coordinates (x5, y5, z5), kept developable (its four sector angles
# sum to 2 pi). Five stages move the bending stiffness K_b 0.5 -> 0.3 and the folding stiffness
# K_f 0.04 -> 0.06. The paper's Fig. 10 (geometry, supports) is not available: docs/paper-comparison.md
# explains the unit and supports chosen here.
name: miura-unit-staged
pattern: {name: miura-unit, params: {theta: 75, a: 25, b: 25, gamma: 30}}
model: {panels: N4B5, bend_rest: as-is}   # the design moves node 5: panels may rest non-planar
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.04, theta1: 45, theta2: 315}   # K_f
  bend: {law: enhanced-linear-spring, k: 0.5, theta1: 45, theta2: 315}    # K_b
supports:
  # Two diagonal corners pinned, the other two resting on the table (z fixed, free in plane):
  # a reading of Fig. 10 that gives the paper's energy levels (docs/paper-comparison.md).
  - {nodes: [0, 8], fix: [x, y, z]}
  - {nodes: [2, 6], fix: [z]}
displacements:
  - {nodes: centre, value: {z: -24.0}}
analysis:
  increments: 60
  stable_tracking: true
objective: stored-energy
design:
  - {node: 4, component: x, lower: 21.4, upper: 26.4}
  - {node: 4, component: y, lower: 27.8, upper: 30.8}
  - {node: 4, component: z, lower: 10.6, upper: 13.6}
constraints:
  - {kind: developability, vertex: 4, tolerance: 1.0e-10}
optimizer:
  algorithm: LD_SLSQP
  xtol_rel: 1.0e-8
  optimality_tolerance: 1.0e-6
  max_evaluations: 100
stages:
  count: 4
  law: linear
  schedule:
    - {key: materials.bend.k, initial: 0.5, final: 0.3}
    - {key: materials.fold.k, initial: 0.04, final: 0.06}
output:
  dir: out/miura-unit-staged
  png: {every: 5, color_by: strain_energy_density}
