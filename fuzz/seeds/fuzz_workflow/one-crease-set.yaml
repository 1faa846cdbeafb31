#set materials.spring.k=0
#set design.0.lower=0.1
#set analysis.increments=20
#set output.png.every=2
#set supports.0.fix=[x]
name: one-crease
pattern:
  name: one-crease
  params: {l0: 2.0, h0: 1.0}
materials:
  bar:    {law: linear-bar, k: 1.0}
  spring: {law: linear-spring, k: 0.025}
supports:
  - nodes: supports
    fix: [x, y]
displacements:
  - nodes: joint
    value: {y: -1.5}
analysis:
  increments: 60
objective: stored-energy
design:
  - {param: h0, lower: 0.01, upper: 1.99}
optimizer:
  algorithm: LD_MMA
  max_evaluations: 100
output:
  dir: out/one-crease
