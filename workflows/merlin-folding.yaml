# MERLIN v1's "Miura folding" example (Miura_Folding.m) at 5 x 5 cells: ConfigMiura(5,5,60,2,2,15),
# E0 = 1e6, A = 0.1, K_f = 0.1, K_b = 1e4 = 1e5 K_f, linear range 0.1..359.9 degrees; node 0 held
# in y, the edge x = 0 in x and its even nodes in z, the even nodes of the edge x = max in z;
# F_x = -1 at every node of that edge; MGDCM with b_lambda = 0.5, 20 increments, at the default
# tolerances. bench/merlin_folding.cpp runs the same path at n x n cells (docs/performance.md).
name: merlin-folding
pattern: {name: miura, params: {x_divs: 5, y_divs: 5, theta: 60, a: 2, b: 2, gamma: 15}}
model: {panels: N4B5, bend_rest: flat}
materials:
  bar:  {law: ogden-bar, E0: 1.0e6, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.1, theta1: 0.1, theta2: 359.9}
  bend: {law: enhanced-linear-spring, k: 1.0e4, theta1: 0.1, theta2: 359.9}
supports:
  - {nodes: [0], fix: [y]}
  - {nodes: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10], fix: [x]}
  - {nodes: [0, 2, 4, 6, 8, 10], fix: [z]}
  - {nodes: [110, 112, 114, 116, 118, 120], fix: [z]}
loads:
  - {nodes: [110, 111, 112, 113, 114, 115, 116, 117, 118, 119, 120], force: {x: -1}}
analysis:
  control: load
  stability: false
  load: {initial_load_factor: 0.5, increments: 20, monitor: {node: 120, component: x}}
output:
  dir: out/merlin-folding
  png: {every: 5, color_by: strain_energy_density}
