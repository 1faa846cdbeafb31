# MERLIN2's displacement-controlled Miura unit cell (reference: tests/data/merlin/m2_unitcell_A_N4B5_*):
# ConfigMiura(1,1,60,2,2,30), N4B5, Ogden bars, enhanced-linear folds and bends, centre node pushed
# down by 0.75 in 150 steps. Node ids are 0-based (MERLIN's minus one).
name: merlin-unitcell
pattern: {name: miura-unit, params: {theta: 60, a: 2, b: 2, gamma: 30}}
model: {panels: N4B5, bend_rest: flat}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.1, theta1: 45, theta2: 315}
  bend: {law: enhanced-linear-spring, k: 1.0, theta1: 45, theta2: 315}
supports:
  - {nodes: [0], fix: [x, y, z]}
  - {nodes: [6], fix: [y, z]}
  - {nodes: [2, 8], fix: [z]}
displacements:
  - {nodes: centre, value: {z: -0.75}}
analysis:
  increments: 150
  stable_tracking: false
  newton: {residual_tolerance: 1.0e-12, correction_tolerance: 1.0e-12}
output:
  dir: out/merlin-unitcell
  png: {every: 15, color_by: strain_energy_density}
