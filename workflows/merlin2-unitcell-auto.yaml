# MERLIN2's displacement-controlled Miura unit cell under its default model (reference:
# tests/data/merlin/m2_unitcell_A_N5B8_*): ConfigMiura(1,1,60,2,2,30), N5B8 with MaterCalib =
# 'auto' (E = 1e3, nu = 0.3, t = 0.25, LScaleFactor = 2), centre node pushed down by 0.75 in 150
# steps. Node ids are 0-based (MERLIN's minus one). docs/merlin.md.
name: merlin2-unitcell-auto
pattern: {name: miura-unit, params: {theta: 60, a: 2, b: 2, gamma: 30}}
model: {calibration: merlin2-auto, E: 1.0e3, nu: 0.3, thickness: 0.25, length_scale: 2}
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
  dir: out/merlin2-unitcell-auto
  png: {every: 15}
