# Bifurcation diagram of the three-crease structure (the paper's Fig. 5 and 7a: K_b = 1.2162,
# K_spr2 = 0.7865), all five joints (asymmetric branches free). Branches are traced by deflated
# continuation; bifurcation.png draws stable runs solid and unstable runs dashed.
name: three-crease-bifurcation
pattern:
  name: three-crease
  params: {theta10: 0.5236, theta20: 0.6236, l1: 8.0, l2: 8.0, symmetric: false}
materials:
  bar:     {law: linear-bar, k: 1.2162}     # K_b
  spring1: {law: linear-spring, k: 0.8}     # K_spr1 (not given by the paper)
  spring2: {law: linear-spring, k: 0.7865}  # K_spr2
supports:
  - {nodes: supports, fix: [x, y]}
displacements:
  - {nodes: joint2, value: {y: -22.0}}
analysis:
  increments: 110
  stable_tracking: true
bifurcation: {steps: 220, max_branches: 16, max_energy: 15}
output:
  dir: out/three-crease-bifurcation
  png: false
