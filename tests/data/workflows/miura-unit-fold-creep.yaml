# Regression scene (found exploring the paper's Miura unit): as miura-unit-fold-jump.yaml, N5B8,
# with a Newton limit of 20. Approaching the fold, each failure halved the step and each converged
# tiny step reset the cut counter: the path crept towards the fold for ever (> 10 min). Now steps
# stop halving at nominal / 2^max_cuts and, at that size, the path leaves the fold downhill.
# tests/regression/fold_test.cpp.
name: miura-unit-fold-creep
pattern:
  name: miura-unit
  params:
    theta: 75
    a: 25
    b: 25
    gamma: 30
    # node 5 (id 4) at (24.28, 29.30, 13.0): a non-developable vertex (angle deficit 0.075 rad)
    coordinates: [0, 0, 0, 0, 21.8910201985, 12.0740728286, 0, 43.7820403969, 0, 23.8829750782, 7.38941820539, 0, 24.28, 29.3, 13, 23.8829750782, 51.1714586023, 0, 47.7659501564, 0, 0, 47.7659501564, 21.8910201985, 12.0740728286, 47.7659501564, 43.7820403969, 0]
model: {panels: N5B8, bend_rest: as-is}   # the design moves node 5: panels may rest non-planar
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.04, theta1: 45, theta2: 315}   # K_f
  bend: {law: enhanced-linear-spring, k: 0.5, theta1: 45, theta2: 315}    # K_b
supports:
  # MERLIN2's unit-cell supports
  - {nodes: [0], fix: [x, y, z]}
  - {nodes: [6], fix: [y, z]}
  - {nodes: [2, 8], fix: [z]}
displacements:
  - {nodes: centre, value: {z: -24.0}}
analysis:
  increments: 60
  stable_tracking: true
  newton: {max_iterations: 20}
objective: stored-energy
output:
  dir: out/miura-unit-fold-creep
  png: false
  vtu: false
