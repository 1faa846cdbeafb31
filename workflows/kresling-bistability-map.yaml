# Where is a Kresling storey bistable? (docs/ensembles.md) A map over two geometric parameters of
# the storey (kresling pattern: `second_height` sets the twist that makes the storey compatible
# at both heights; `radius` of its polygons), each cell a full analysis of the push of
# kresling-snap.yaml (the top pushed down by 1.3, then released: the verdict and the barrier).
#   oristudio sweep workflows/kresling-bistability-map.yaml
#   mpirun -n 2 oristudio sweep workflows/kresling-bistability-map.yaml   (the same ensemble.csv)
name: kresling-bistability-map
pattern: {name: kresling, params: {n: 6, storeys: 1, radius: 1.0, height: 1.5, second_height: 0.5}}
model: {panels: N4B5}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 30, theta2: 330}
supports:
  - {nodes: bottom, fix: [x, y, z]}
displacements:
  - {nodes: top, value: {z: -1.3}}
analysis:
  increments: 60
  stable_tracking: true
ensemble:
  parameters:
    - {key: pattern.params.second_height, from: 0.1, to: 1.1, count: 6}
    - {key: pattern.params.radius, from: 0.8, to: 1.3, count: 6}
output:
  dir: out/kresling-bistability-map
