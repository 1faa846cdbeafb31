# A Kresling storey designed bistable (patterns/kresling.cpp, docs/patterns.md): hexagons of
# radius 1, generated at height 1.5 with the twist that makes its triangles fit again at height
# 0.5 (24.7 degrees there, 95.3 degrees at the second state). The bottom hexagon is fixed; the
# top hexagon is pushed down by 1.3 under displacement control (its nodes' z prescribed, free to
# turn in x and y) with stable tracking. The bars stretch between the two heights and relax again
# at 0.5: the energy profile has a second, interior minimum there, where the reaction changes sign
# a second time (from pulling back to pushing), and the state is stable. Past it the storey is
# squeezed towards flat and the energy rises again.
# The same snap under load control (MGDCM): workflows/kresling-snap-load.yaml.
name: kresling-snap
pattern: {name: kresling, params: {n: 6, storeys: 1, radius: 1.0, height: 1.5, second_height: 0.5}}
model: {panels: N4B5}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 30, theta2: 330}
supports:
  - {nodes: bottom, fix: [x, y, z]}
displacements:
  - {nodes: top, value: {z: -1.3}}
analysis:
  increments: 130
  stable_tracking: true
output:
  dir: out/kresling-snap
  png: {every: 10, width: 600, height: 450, color_by: strain_energy_density}
