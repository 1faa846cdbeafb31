# MERLIN2's freeform example GMiura_pointload.m from its own kind of input: a freeform generalised
# Miura-ori read from an OBJ file (81 vertices, 64 quads), N5B8 with MaterCalib = 'auto' (E = 1e3,
# nu = 0.3, t = 0.25, LScaleFactor = 2), one vertex pushed 30 along -y in 200 displacement steps.
# MERLIN2's own GMiura_FreeformOri.obj carries no licence, so tests/data/obj/gmiura_freeform.obj is
# an equivalent made by make_gmiura_obj.py (same topology and size; docs/merlin.md). The supports
# take the roles of MERLIN2's vertices 8 (x, y, z), 2 (y, z) and 59 (x, z, pushed in y); with
# MERLIN2's own file they are OBJ vertices 8, 2 and 59, i.e. node ids 7, 1 and 58:
#   ./build/studio/oristudio run workflows/merlin2-gmiura.yaml \
#       --set pattern.params.file=/path/to/GMiura_FreeformOri.obj \
#       --set 'supports.0.nodes=[7]' --set 'supports.1.nodes=[1]' --set 'supports.2.nodes=[58]' \
#       --set 'displacements.0.nodes=[58]'
name: merlin2-gmiura
pattern:
  name: obj-file
  params: {file: ../tests/data/obj/gmiura_freeform.obj}
model: {calibration: merlin2-auto, E: 1.0e3, nu: 0.3, thickness: 0.25, length_scale: 2}
supports:
  - {nodes: [17], fix: [x, y, z]}   # OBJ vertex 18 (MERLIN2's 8)
  - {nodes: [13], fix: [y, z]}      # OBJ vertex 14 (MERLIN2's 2)
  - {nodes: [60], fix: [x, z]}      # OBJ vertex 61 (MERLIN2's 59)
displacements:
  - {nodes: [60], value: {y: -30}}
analysis:
  increments: 200
  merlin2_steps: true
  stable_tracking: false
  newton: {residual_tolerance: 1.0e-10, correction_tolerance: 1.0e-10}
output:
  dir: out/merlin2-gmiura
  png: {every: 20}
