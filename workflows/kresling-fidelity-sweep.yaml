# Which fidelity can I trust for a verdict? (docs/speed-accuracy.md, "Decisions") The Kresling
# storey of kresling-bistability-map.yaml over second_height, at each fidelity preset (draft,
# standard, exact: increments, Newton tolerances, panel scheme); the share of cases whose verdict
# (bistable or not) agrees with `exact`, and the error in the barrier, follow from ensemble.csv.
# No analysis.increments here: the presets set it.
name: kresling-fidelity-sweep
pattern: {name: kresling, params: {n: 6, storeys: 1, radius: 1.0, height: 1.5, second_height: 0.5}}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 30, theta2: 330}
supports:
  - {nodes: bottom, fix: [x, y, z]}
displacements:
  - {nodes: top, value: {z: -1.3}}
analysis:
  stable_tracking: true
ensemble:
  parameters:
    - {key: pattern.params.second_height, from: 0.1, to: 1.1, count: 11}
    - {key: fidelity, values: [draft, standard, exact]}
output:
  dir: out/kresling-fidelity-sweep
