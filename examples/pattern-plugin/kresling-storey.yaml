# Uses the out-of-tree "kresling-storey" pattern plugin of this folder (kresling_storey.cpp): one
# storey of a Kresling tower, 12 triangular panels, pushed down by 1.0 from its height 1.5. The
# plugin is found through plugin_paths, relative to THIS file (build it first, see README.md).
#
# The design: the twist of the storey that gives the largest energy barrier between its two
# stable states (energy-barrier, weight -1). The smaller the twist, the lower the second stable
# state and the deeper its well, until the stroke no longer reaches it (below ~23.8 degrees there
# is no barrier on the path: those designs are infeasible). The gradient uses the plugin's exact
# d(nodes)/d(twist) (kresling_storey.cpp, jacobian()): summary.json's
# optimizer.numerical_geometry_jacobian is false.
name: kresling-storey
plugin_paths: [build/plugins]
pattern:
  name: kresling-storey
  params: {n: 6, radius: 1.0, height: 1.5, twist: 30}
materials:                          # all panels are triangles: no bending hinges, no `bend`
  bar:  {law: linear-bar, k: 100.0}
  fold: {law: linear-spring, k: 0.01}
supports:
  - {nodes: bottom, fix: [x, y, z]} # node set of the plugin: the bottom polygon
displacements:
  - {nodes: top, value: {z: -1.0}}  # the top polygon moves down, free to turn
analysis:
  increments: 50
objective: {name: energy-barrier, weight: -1}
design:
  - {param: twist, lower: 20, upper: 50}
optimizer: {algorithm: LD_MMA, xtol_rel: 1.0e-8, max_evaluations: 100}
output:
  dir: out/kresling-storey
  png: false
  plots: false
