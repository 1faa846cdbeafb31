# A multi-start with two known optima (docs/ensembles.md). A two-storey Kresling tower (each storey
# 1.5 high) is pressed down by 0.9; the design is the storeys' second stable height s. Two designs
# store (almost) nothing at the end: s = 0.6, one storey snapped to its second height and the
# other still at 1.5 (1.5 + 0.6 = 2.1), and s = 1.05, both storeys at their second height
# (2 x 1.05 = 2.1). A local optimizer started on one side finds one of them; the multi-start
# reports both, with how many starts reached each.
#   oristudio sweep workflows/kresling-multistart.yaml
name: kresling-multistart
pattern: {name: kresling, params: {n: 6, storeys: 2, radius: 1.0, height: 1.5, second_height: 0.8}}
model: {panels: N4B5}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 30, theta2: 330}
supports:
  - {nodes: bottom, fix: [x, y, z]}
displacements:
  - {nodes: top, value: {z: -0.9}}
analysis:
  increments: 30
  stable_tracking: false
  stability: false
objective: stored-energy
design:
  - {param: second_height, lower: 0.3, upper: 1.3}
optimizer:
  algorithm: LD_MMA
  xtol_rel: 1.0e-8
  optimality_tolerance: 1.0e-7
  max_evaluations: 60
ensemble:
  seed: 2
  multistart: {starts: 6, tolerance: 0.02}
output:
  dir: out/kresling-multistart
  png: false
