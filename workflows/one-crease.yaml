# The paper's Section 2: singly corrugated origami with one crease (Wang & Liu, Fig. 1-2).
# Two bars of length l0 and one rotational spring; the middle joint is pushed down by 1.5.
# The optimizer finds the joint height h0 that stores the least energy at the end: 0.7396.
name: one-crease
pattern:
  name: one-crease
  params: {l0: 2.0, h0: 1.0}        # h0 = 1.0 is the paper's unoptimized design
materials:
  bar:    {law: linear-bar, k: 1.0}       # K_b
  spring: {law: linear-spring, k: 0.025}  # K_spr
supports:
  - nodes: supports                 # the pattern's two pinned supports
    fix: [x, y]
displacements:
  - nodes: joint                    # the middle joint moves down by u = 1.5
    value: {y: -1.5}
analysis:
  increments: 60
  newton: {residual_tolerance: 1.0e-12}
objective: stored-energy
design:
  - {param: h0, lower: 0.01, upper: 1.99}
optimizer:
  algorithm: LD_MMA
  xtol_rel: 1.0e-10
  optimality_tolerance: 1.0e-10
  max_evaluations: 100
output:
  dir: out/one-crease
  png: {every: 5, width: 800, height: 600, color_by: bar_strain}
