# One waterbomb base (patterns/waterbomb.cpp: the six-crease vertex, a unit of side 1) folded by
# beta = 30 degrees, its centre 0.25 above its corners. The four corners are pinned where the
# folded unit has them; the centre is pushed down by 0.65 (displacement control, stable
# tracking). To pass the corners' plane the unit must stretch its panels (the corners are closer
# than the flat sheet's); past it the unit finds its mirror image, centre 0.25 below the corners,
# with every bar at its rest length again: a second stable state (bistable pop-through), where
# only the creases store energy (they are folded the other way).
name: waterbomb-popthrough
pattern: {name: waterbomb, params: {m: 1, n: 1, a: 1.0, fold: 30}}
model: {panels: N4B5}
materials:
  bar:  {law: ogden-bar, E0: 1.0e4, A: 0.1}
  fold: {law: enhanced-linear-spring, k: 0.01, theta1: 30, theta2: 330}
supports:
  - {nodes: corners, fix: [x, y, z]}
displacements:
  - {nodes: centre, value: {z: -0.65}}
analysis:
  increments: 130
  stable_tracking: true
output:
  dir: out/waterbomb-popthrough
  png: {every: 10, width: 600, height: 450, color_by: strain_energy_density}
