# The Kresling storey of workflows/kresling-snap.yaml under load control: a downward force on
# every node of the top hexagon, followed by MGDCM (the arc-length-like method that passes limit
# points). The load factor rises to the limit point (the largest force the storey carries), falls
# through zero at the unstable state between the wells, turns negative (the storey must be held
# back from snapping), and crosses zero again at the second stable state, height 0.5: under a
# force-controlled press the storey snaps from the limit point to the far side of that well.
# The path stops once the top has moved 1.2 down.
name: kresling-snap-load
pattern: {name: kresling, params: {n: 6, storeys: 1, radius: 1.0, height: 1.5, second_height: 0.5}}
model: {panels: N4B5}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 30, theta2: 330}
supports:
  - {nodes: bottom, fix: [x, y, z]}
loads:
  - {nodes: top, force: {z: -1.0}}
analysis:
  control: load
  load: {initial_load_factor: 0.5, increments: 400, max_displacement: 1.2, monitor: {node: 6, component: z}}
output:
  dir: out/kresling-snap-load
  png: {every: 20, width: 600, height: 450, color_by: strain_energy_density}
