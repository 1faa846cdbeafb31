# How robust is the one-crease truss's bistability to imperfect nodes? (docs/ensembles.md) A sweep
# of the spring stiffness across the nominal bistability boundary (bistable at k = 0.030, not at
# 0.035 for h0 = 0.7), each cell analysed as 20 copies with every node coordinate perturbed
# (gaussian, standard deviation 0.01): P(bistable) per cell in cells.csv and
# ensemble_robustness.png. 200 planar analyses, a few seconds.
#   oristudio sweep workflows/one-crease-robustness.yaml
name: one-crease-robustness
pattern: {name: one-crease, params: {l0: 2.0, h0: 0.7}}
materials:
  bar:    {law: linear-bar, k: 1.0}
  spring: {law: linear-spring, k: 0.025}
supports: [{nodes: supports, fix: [x, y]}]
displacements: [{nodes: joint, value: {y: -1.5}}]
analysis: {increments: 30}
ensemble:
  seed: 7
  parameters:
    - {key: materials.spring.k, from: 0.024, to: 0.042, count: 10}
  imperfections: {copies: 20, amplitude: 0.01, distribution: gaussian}
output:
  dir: out/one-crease-robustness
