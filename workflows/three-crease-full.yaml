# The three-crease structure of workflows/three-crease.yaml modelled with all five joints
# (symmetric: false): asymmetric modes are free. The symmetric path loses stability at
# u ~ 1.45 and regains it at u ~ 4.1 (a pitchfork pair, docs/three-crease.md); with stable
# tracking the analysis follows the stable asymmetric branch in between.
name: three-crease-full
pattern:
  name: three-crease
  params: {theta10: 0.5236, theta20: 0.6236, l1: 8.0, l2: 8.0, symmetric: false}
materials:
  bar:     {law: linear-bar, k: 1.2}        # K_b
  spring1: {law: linear-spring, k: 0.8}     # K_spr1 (not given by the paper)
  spring2: {law: linear-spring, k: 0.8}     # K_spr2
supports:
  - nodes: supports                 # both ends pinned
    fix: [x, y]
displacements:
  - nodes: joint2                   # joint 2 moves down by u = 22
    value: {y: -22.0}
analysis:
  increments: 220
  stability: true
  stable_tracking: true
  newton: {residual_tolerance: 1.0e-12}
output:
  dir: out/three-crease-full
  png: {every: 20, width: 800, height: 600, color_by: bar_strain}
