# The paper's Section 3.3: multi-stage optimization of the three-crease structure. Design
# variables theta10, theta20 (|theta| < pi/2, eq. 17), the reach condition of eq. (17), and 11
# stages (M = 10) moving K_b 1.2 -> 1.8 and K_spr2 0.8 -> 0.3 by eq. (26), with the step and
# optimality tolerances moved by eq. (27). Half structure (see workflows/three-crease.yaml).
name: three-crease-staged
pattern:
  name: three-crease
  params: {theta10: 0.5236, theta20: 0.6236, l1: 8.0, l2: 8.0, symmetric: true}
materials:
  bar:     {law: linear-bar, k: 1.2}        # K_b
  spring1: {law: linear-spring, k: 0.8}     # K_spr1 (not given by the paper)
  spring2: {law: linear-spring, k: 0.8}     # K_spr2
supports:
  - {nodes: supports, fix: [x, y]}
  - {nodes: auxiliary, fix: [x, y]}
  - {nodes: joint2, fix: [x]}
displacements:
  - {nodes: joint2, value: {y: -22.0}}
analysis:
  increments: 110
  stable_tracking: true
objective: stored-energy
design:
  - {param: theta10, lower: -1.5707, upper: 1.5707}
  - {param: theta20, lower: -1.5707, upper: 1.5707}
constraints:
  - {kind: reach, chain: [0, 1, 2]}      # eq. (17): l1(1 + sin th10) + l2(1 + sin th20) > u
optimizer:
  algorithm: LD_SLSQP           # converges every stage (LD_MMA stops on the budget at stage 10)
  max_evaluations: 100
stages:
  count: 10
  law: cubic
  schedule:
    - {key: materials.bar.k, initial: 1.2, final: 1.8}
    - {key: materials.spring2.k, initial: 0.8, final: 0.3}
    - {key: optimizer.xtol_rel, initial: 1.0e-3, final: 1.0e-10}
    - {key: optimizer.optimality_tolerance, initial: 1.0e-3, final: 1.0e-6}
output:
  dir: out/three-crease-staged
  png: {every: 10, color_by: bar_strain}
