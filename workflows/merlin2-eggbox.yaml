# MERLIN2's ConfigEggbox generator under its default model: an egg-box sheet of 2 x 2 unit cells
# (ConfigEggbox(2, 2, 60, 2, 2, 30), the `eggbox` pattern plugin, node for node), N5B8 with
# MaterCalib = 'auto' (E = 1e3, nu = 0.3, t = 0.25, Ls at its default 2 mean(L_F)), the middle
# vertex pushed down by 0.5 in 100 displacement steps with the sheet's corners held in z and
# the minimum in-plane supports. docs/merlin.md.
name: merlin2-eggbox
pattern: {name: eggbox, params: {x_divs: 2, y_divs: 2, theta: 60, a: 2, b: 2, gamma: 30}}
model: {calibration: merlin2-auto, E: 1.0e3, nu: 0.3, thickness: 0.25}
supports:
  - {nodes: [0], fix: [x, y, z]}
  - {nodes: [20], fix: [y, z]}
  - {nodes: [4, 24], fix: [z]}
displacements:
  - {nodes: centre, value: {z: -0.5}}
analysis:
  increments: 100
  merlin2_steps: true
  stable_tracking: false
  newton: {residual_tolerance: 1.0e-10, correction_tolerance: 1.0e-10}
output:
  dir: out/merlin2-eggbox
  png: {every: 20}
