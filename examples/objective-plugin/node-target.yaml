# The paper's three-crease structure (Section 3, half model) designed so that joint 1 ends at a
# chosen point when joint 2 is pressed down by 22: the out-of-tree objective node-target
# (node_target.cpp) on node 1 (joint1). The target is where joint 1 ends for theta10 = 0.45,
# theta20 = 0.70 (measured with this workflow's analysis at those angles), so the optimum from
# the paper's start (0.5236, 0.6236) is known. Check the objective's gradient first:
#   oristudio check-gradient node-target.yaml
name: node-target
plugin_paths: [build/plugins]
pattern:
  name: three-crease
  params: {theta10: 0.5236, theta20: 0.6236, l1: 8.0, l2: 8.0, symmetric: true}
materials:
  bar:     {law: linear-bar, k: 1.2}
  spring1: {law: linear-spring, k: 0.8}
  spring2: {law: linear-spring, k: 0.8}
supports:
  - {nodes: supports, fix: [x, y]}
  - {nodes: auxiliary, fix: [x, y]}
  - {nodes: joint2, fix: [x]}
displacements:
  - {nodes: joint2, value: {y: -22.0}}
analysis:
  increments: 110
  newton: {residual_tolerance: 1.0e-12}
objective:
  - {name: node-target, node: 1, x: 6.176856, y: -7.176304}
design:
  - {param: theta10, lower: 0.2, upper: 1.2}
  - {param: theta20, lower: 0.2, upper: 1.2}
optimizer:
  algorithm: LD_SLSQP
  max_evaluations: 100
output:
  dir: out/node-target
  png: false
  vtu: false
