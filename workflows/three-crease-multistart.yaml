# Multi-start (docs/ensembles.md): the three-crease structure's single optimization (stage-1
# materials of the paper's multi-stage strategy, eq. 26), restarted from 12 designs of a Latin
# hypercube over the design bounds. `oristudio sweep workflows/three-crease-multistart.yaml`.
# Within the bounds and the reach constraint every start reaches the same optimum
# (theta10 = 0.98924, theta20 = 0.55004, E = 2.617330): the problem is unimodal at this stage.
name: three-crease-multistart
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
  increments: 44
  stable_tracking: true
objective: stored-energy
design:
  - {param: theta10, lower: -1.5707, upper: 1.5707}
  - {param: theta20, lower: -1.5707, upper: 1.5707}
constraints:
  - {kind: reach, chain: [0, 1, 2]}
optimizer:
  algorithm: LD_SLSQP
  max_evaluations: 100
  xtol_rel: 1.0e-8
ensemble:
  seed: 1
  multistart: {starts: 12, tolerance: 0.01}
output: {dir: out/three-crease-multistart}
