# Shape optimization over a generator parameter: the Kresling storey of
# workflows/kresling-snap.yaml (height 1.5) is pressed to height 0.6; the design variable is the
# storey's second stable height h2 (patterns/kresling.cpp: it sets the twist), the objective the
# energy stored at the end of the press. The initial design (h2 = 0.5) arrives at 0.6 with its
# bars stretched; the optimum puts the second stable state where the press ends, h2* close to
# 0.6 (not exactly: the folds pull a little), where only the creases store energy.
# The gradient is the exact adjoint chained with the generator's exact node Jacobian
# (tests/regression/generators_test.cpp checks it against finite differences).
name: kresling-design
pattern: {name: kresling, params: {n: 6, storeys: 1, radius: 1.0, height: 1.5, second_height: 0.5}}
model: {panels: N4B5}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 30, theta2: 330}
supports:
  - {nodes: bottom, fix: [x, y, z]}
displacements:
  - {nodes: top, value: {z: -0.9}}
analysis:
  increments: 45
  stable_tracking: false
  stability: false
objective: stored-energy
design:
  - {param: second_height, lower: 0.3, upper: 1.0}
optimizer:
  algorithm: LD_MMA
  xtol_rel: 1.0e-8
  optimality_tolerance: 1.0e-7
  max_evaluations: 60
output:
  dir: out/kresling-design
  png: false
