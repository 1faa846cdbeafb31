# Bistability by design: the one-crease structure of workflows/one-crease.yaml (the paper's
# Section 2: two bars of length l0 = 2, one rotational spring, the joint pushed down by 1.5), with
# the joint height h0 chosen to MAXIMISE the energy barrier between the two stable states
# (energy-barrier with weight -1; its definition: docs/adjoint.md, "The energy barrier").
#
# A barrier needs a local minimum of the energy after the peak: the second stable state, near the
# mirror image of the truss (a joint displacement of about 2 h0). Below h0 ~ 0.64 the spring
# stiffens the truss so much that the profile is monotone; the taller the truss, the higher the
# barrier, until the second stable state moves past the end of the stroke (h0 ~ 0.82): there the
# barrier is undefined and the optimizer treats the design as infeasible. The optimum is the
# tallest truss whose second stable state the stroke still reaches: h0* = 0.8207, barrier 0.00838,
# its second stable state at the end of the stroke (tests/regression/barrier_test.cpp checks it
# against a sweep of h0). Counting the last state as a valley, as energy-barrier once did, sends
# the optimizer to the upper bound, to profiles that only fall after the peak.
name: one-crease-barrier
pattern:
  name: one-crease
  params: {l0: 2.0, h0: 0.7}
materials:
  bar:    {law: linear-bar, k: 1.0}       # K_b
  spring: {law: linear-spring, k: 0.025}  # K_spr
supports:
  - nodes: supports
    fix: [x, y]
displacements:
  - nodes: joint
    value: {y: -1.5}
analysis:
  increments: 60
  newton: {residual_tolerance: 1.0e-12}
objective: {name: energy-barrier, weight: -1}   # maximise the barrier
design:
  - {param: h0, lower: 0.5, upper: 1.5}
optimizer:
  algorithm: LD_MMA
  xtol_rel: 1.0e-10
  max_evaluations: 150
output:
  dir: out/one-crease-barrier
  png: {every: 5, width: 800, height: 600, color_by: bar_strain}
