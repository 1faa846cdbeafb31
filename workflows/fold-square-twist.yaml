# A square twist imported from a FOLD file (patterns/fold_file.cpp, docs/import.md): the flat
# crease pattern tests/data/fold/square_twist_flat.fold (4 x 4 sheet, 0.5 x 0.5 central square
# rotated pleats at 20 degrees). Analysis only: the four sheet corners are pinned and one corner
# of the central square is pushed down by 0.4.
# The `file:` path is relative to this workflow file, so it runs from any folder:
#   ./build/studio/oristudio run workflows/fold-square-twist.yaml
name: fold-square-twist
pattern:
  name: fold-file
  params:
    file: ../tests/data/fold/square_twist_flat.fold   # relative to this workflow file
    rest_angles: geometry            # flat: every fold rests at pi
model: {panels: N4B5, bend_rest: flat}
materials:                           # MERLIN-like: stiff bars, panels 10x stiffer than folds
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.1, theta1: 45, theta2: 315}
  bend: {law: enhanced-linear-spring, k: 1.0, theta1: 45, theta2: 315}
supports:
  - {nodes: {set: corners}, fix: [x, y, z]}   # the pattern's node set: the 4 sheet corners
displacements:
  - {nodes: [0], value: {z: -0.4}}            # vertex 0: corner (-0.5, -0.5) of the central square
analysis:
  increments: 40
  newton: {residual_tolerance: 1.0e-10, correction_tolerance: 1.0e-12}
output:
  dir: out/fold-square-twist
  png: {every: 10, width: 800, height: 600, color_by: strain_energy_density}
