# The paper's Section 4.3 (Wang & Liu, Fig. 11a/b) under a second reading of its unavailable
# Fig. 10: MERLIN2's unit-cell supports (one corner pinned, one corner on a roller along x, the
# other two on the table), which let the unit fold without deforming its panels. Under them an
# exactly developable centre vertex folds smoothly through the flat state, so the unoptimized
# design here starts non-developable: node 5 raised to z = 13.5 (its four sector angles fall
# 0.126 rad short of 2 pi, a cone), which has to pop through. The optimizer brings node 5 back to
# developable within the paper's own reported deviation, 0.0153 rad (a band |h| <= 0.0153; with
# `--unset constraints.0.band` it is exact, and the optimum is then no longer bistable).
# What this reading shows and what it does not: docs/paper-comparison.md.
name: miura-unit-popthrough
pattern: {name: miura-unit, params: {theta: 75, a: 25, b: 25, gamma: 30}}
model: {panels: N4B5, bend_rest: as-is}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.04, theta1: 45, theta2: 315}   # K_f
  bend: {law: enhanced-linear-spring, k: 0.5, theta1: 45, theta2: 315}    # K_b
supports:
  - {nodes: [0], fix: [x, y, z]}
  - {nodes: [6], fix: [y, z]}
  - {nodes: [2, 8], fix: [z]}
displacements:
  - {nodes: centre, value: {z: -24.0}}
analysis:
  increments: 60
  stable_tracking: true
objective: stored-energy
design:
  - {node: 4, component: x, lower: 21.4, upper: 26.4, initial: 24.28}
  - {node: 4, component: y, lower: 29.0, upper: 29.6, initial: 29.30}
  - {node: 4, component: z, lower: 10.6, upper: 13.6, initial: 13.5}
constraints:
  - {kind: developability, vertex: 4, band: 0.0153, tolerance: 1.0e-10}   # the paper: "up to a deviation of 0.0153"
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
  dir: out/miura-unit-popthrough
  png: {every: 5, color_by: strain_energy_density}
