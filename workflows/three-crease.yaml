# The paper's Section 3: singly corrugated origami with three creases (Wang & Liu, Fig. 3),
# the unoptimized design (theta10 = 0.5236, theta20 = 0.6236, l1 = l2 = 8) with the stage-1
# material parameters of the multi-stage strategy (eq. 26: K_b = 1.2, K_spr2 = 0.8).
# Half structure (symmetric: true, the paper's "only half DOFs"): the left support, joint 1,
# joint 2 on the symmetry axis and an auxiliary node on the axis; the pattern repeats elements
# so the energy is the full structure's eq. (14)-(16). See docs/three-crease.md.
name: three-crease
pattern:
  name: three-crease
  params: {theta10: 0.5236, theta20: 0.6236, l1: 8.0, l2: 8.0, symmetric: true}
materials:
  bar:     {law: linear-bar, k: 1.2}        # K_b (eq. 15: U_bar = K_b (l' - l)^2 per bar pair)
  spring1: {law: linear-spring, k: 0.8}     # K_spr1: not given by the paper; = K_spr2 of stage 1
  spring2: {law: linear-spring, k: 0.8}     # K_spr2
supports:
  - nodes: supports                 # the pinned support
    fix: [x, y]
  - nodes: auxiliary                # reference node on the symmetry axis
    fix: [x, y]
  - nodes: joint2                   # symmetry: joint 2 stays on the axis
    fix: [x]
displacements:
  - nodes: joint2                   # joint 2 moves down by u = 22
    value: {y: -22.0}
analysis:
  increments: 220
  stability: true
  newton: {residual_tolerance: 1.0e-12}
output:
  dir: out/three-crease
  png: {every: 20, width: 800, height: 600, color_by: bar_strain}
