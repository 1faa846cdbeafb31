# The Miura 5x5 pop-through of workflows/merlin-miura5x5.yaml, under displacement control of the
# centre node with stable tracking: where the displacement-controlled branch ends (a fold) or
# turns unstable, the solver moves to the nearby stable branch and records a branch switch with
# the energy drop ("sudden drop").
name: miura5x5-popthrough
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
displacements:
  - {nodes: centre, value: {z: -2.6}}
analysis:
  increments: 130
  stable_tracking: true
output:
  dir: out/miura5x5-popthrough
  png: {every: 10, color_by: strain_energy_density}
