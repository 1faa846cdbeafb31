# The bistable square twist (Silverberg et al., Nature Materials 14, 389 (2015); docs/patterns.md):
# the 4 x 4 sheet of square-twist-fold.yaml (pleats of width 1, twist 30 degrees), pre-creased:
# every crease rests at a fold of 90 degrees (rest_fold), as a creased sheet does. The panels
# bend (K_bend = 1) 100 times more stiffly than the creases fold (K_fold = 0.01). The sheet
# starts flat-folded (folded: true; its layers 0.02 apart), its corners on the table on a square
# of side 2. Corner S2 is drawn out along the diagonal to where the flat sheet has it, S0 held,
# S1 and S3 on rollers (the corners stay on a square), the central square free to turn back by
# 180 - 2 * twist = 120 degrees against them. The pattern has no rigid folding motion: between the folded and
# the unfolded state the panels must bend, and that bending is the energy barrier. Releasing
# the corners near the end finds the second stable state, the unfolded sheet (summary.json:
# bistable); the folded start is itself a stable state (tests/regression/square_twist_test.cpp).
name: square-twist-bistable
pattern: {name: square-twist, params: {size: 4, twist: 30, width: 1, rest_fold: 90, folded: true, gap: 0.02}}
model: {panels: N4B5, bend_rest: flat}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 10, theta2: 350}
  bend: {law: enhanced-linear-spring, k: 1.0, theta1: 10, theta2: 350}
# Nodes 12..15 are the sheet corners S0..S3 (patterns/square_twist.cpp), folded at (1, 1),
# (-1, 1), (-1, -1), (1, -1).
supports:
  - {nodes: [12], fix: [x, y, z]}
  - {nodes: [13], fix: [y, z]}
  - {nodes: [15], fix: [x, z]}
  - {nodes: [14], fix: [z]}
displacements:
  - {nodes: [14], value: {x: -2.0, y: -2.0}}
analysis:
  increments: 100
  stable_tracking: true
output:
  dir: out/square-twist-bistable
  png: {every: 10, width: 600, height: 450, color_by: strain_energy_density}
