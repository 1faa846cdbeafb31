#set pattern.params.frame=1
#set stages=~
name: fold
pattern:
  name: fold-file
  params: {file: ../tests/data/fold/frames.fold, rest_angles: geometry}
materials:
  bar: {law: linear-bar, k: 1.0}
  fold: {law: linear-spring, k: 0.1}
  bend: {law: linear-spring, k: 1.0}
supports:
  - nodes: corners
    fix: [x, y, z]
displacements:
  - nodes: {nearest: [0, 0, 0]}
    value: {z: -0.1}
analysis:
  increments: 5
