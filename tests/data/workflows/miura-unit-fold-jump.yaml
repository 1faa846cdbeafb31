# Regression scene (found exploring the paper's Miura unit): MERLIN2's unit-cell supports and a
# non-developable centre node (raised to z = 13). At the fold of the displacement-controlled path
# (d ~ 13.79) Newton from the predictor used to converge to a distant, high-energy state
# (E 6.17 -> 120, ending at 1452) and the solver accepted it. Now the jump is caught and the path
# leaves the fold downhill (E 6.17 -> 5.62, ending at 2.681). tests/regression/fold_test.cpp.
name: miura-unit-fold-jump
pattern:
  name: miura-unit
  params:
    theta: 75
    a: 25
    b: 25
    gamma: 30
    # node 5 (id 4) raised to z = 13.0: a non-developable vertex (angle deficit 0.078 rad)
    coordinates: [0, 0, 0, 0, 21.8910201985, 12.0740728286, 0, 43.7820403969, 0, 23.8829750782, 7.38941820539, 0, 23.882975, 29.280438, 13, 23.8829750782, 51.1714586023, 0, 47.7659501564, 0, 0, 47.7659501564, 21.8910201985, 12.0740728286, 47.7659501564, 43.7820403969, 0]
model: {panels: N4B5, bend_rest: as-is}   # the design moves node 5: panels may rest non-planar
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.05, theta1: 45, theta2: 315}   # K_f
  bend: {law: enhanced-linear-spring, k: 0.4, theta1: 45, theta2: 315}    # K_b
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
objective: stored-energy
output:
  dir: out/miura-unit-fold-jump
  png: false
  vtu: false
