# A folded Miura-ori of 8 x 8 panels read from an OBJ mesh (tests/data/obj/miura_8x8.obj, written by
# make_miura_obj.py in the size and vertex layout of MERLIN2's freeform example
# GMiura_FreeformOri.obj; patterns/obj_file.cpp, docs/import.md). Interior edges are creases, the
# rest boundary; N5B8 panels. One corner pinned, two more on rollers, the far corner (OBJ vertex 81)
# pushed down by 2.
#   ./build/studio/oristudio run workflows/obj-miura.yaml
name: obj-miura
pattern:
  name: obj-file
  params:
    file: ../tests/data/obj/miura_8x8.obj   # relative to this workflow file
model: {panels: N5B8, bend_rest: as-is}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.1, theta1: 45, theta2: 315}
  bend: {law: enhanced-linear-spring, k: 1.0, theta1: 45, theta2: 315}
supports:
  - {nodes: [0], fix: [x, y, z]}
  - {nodes: [8], fix: [x, z]}
  - {nodes: [72], fix: [z]}
displacements:
  - {nodes: [80], value: {z: -2}}
analysis:
  increments: 20
  newton: {residual_tolerance: 1.0e-10, correction_tolerance: 1.0e-12}
output:
  dir: out/obj-miura
  png: {every: 5, width: 800, height: 600, color_by: strain_energy_density}
