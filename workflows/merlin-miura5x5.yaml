# MERLIN v1's "Miura pop-through" example (reference: tests/data/merlin/m1_miura5x5_bistable_*):
# ConfigMiura(5,5,60,2,2,30), point load F_z = -1 at the centre node (MERLIN's 61), load control
# with MGDCM. Supports as in MERLIN's script (0-based ids here).
name: merlin-miura5x5
pattern: {name: miura, params: {x_divs: 5, y_divs: 5, theta: 60, a: 2, b: 2, gamma: 30}}
model: {panels: N4B5, bend_rest: flat}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.1, theta1: 45, theta2: 315}
  bend: {law: enhanced-linear-spring, k: 1.0, theta1: 45, theta2: 315}
supports:
  - {nodes: [0], fix: [x, y, z]}
  - {nodes: [2, 4, 6, 8, 10], fix: [x, z]}
  - {nodes: [110], fix: [y, z]}
  - {nodes: [112, 114, 116, 118, 120], fix: [z]}
loads:
  - {nodes: centre, force: {z: -1}}
analysis:
  control: load
  stability: false
  load: {initial_load_factor: 0.06, increments: 160, monitor: {node: 60, component: z}}
output:
  dir: out/merlin-miura5x5
  png: {every: 10, color_by: strain_energy_density}
