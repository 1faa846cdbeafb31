# Shape optimization at scale: a Miura sheet of 10 x 10 cells (MERLIN's ConfigMiura
# (10,10,60,2,2,30), the materials and supports of workflows/merlin-miura5x5.yaml for n = 10, as
# bench/scaling.cpp builds it) has its centre node pushed down by 1 in 5 increments; the design
# is the undeformed z of every interior node (361 variables, each within 0.5 of the pattern's
# z), the objective the energy stored at the end of the push. The gradient is the exact adjoint
# (docs/adjoint.md); one gradient costs less than a Newton iteration of the path
# (bench/shape_at_scale.cpp, docs/performance.md "Shape design at scale"). The budget of 15
# evaluations is a demonstration (about two minutes on a shared 2-core machine: the stored energy
# falls from 0.585 to 0.287 in 9 iterations); the run then ends "evaluation budget exhausted"
# (exit code 3): raise optimizer.max_evaluations for the optimum.
name: miura10x10-shape
pattern: {name: miura, params: {x_divs: 10, y_divs: 10, theta: 60, a: 2, b: 2, gamma: 30}}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.1, theta1: 45, theta2: 315}
  bend: {law: enhanced-linear-spring, k: 1.0, theta1: 45, theta2: 315}
supports:
  - {nodes: [0], fix: [x, y, z]}
  - {nodes: [2, 4, 6, 8, 10, 12, 14, 16, 18, 20], fix: [x, z]}
  - {nodes: [420], fix: [y, z]}
  - {nodes: [422, 424, 426, 428, 430, 432, 434, 436, 438, 440], fix: [z]}
displacements:
  - {nodes: centre, value: {z: -1.0}}
analysis:
  increments: 5
  stability: false
  stable_tracking: false
objective: stored-energy
design:
  - {nodes: interior, component: z, move: 0.5}
optimizer:
  algorithm: LD_MMA
  max_evaluations: 15
output:
  dir: out/miura10x10-shape
  png: false
