# Uses the out-of-tree "zigzag" pattern plugin of this folder (zigzag.cpp).
# The plugin is found through plugin_paths, which is relative to THIS file: build it first with
#   cmake -S . -B build -DOriStudio_DIR=<OriStudio build or install>  &&  cmake --build build
# so that build/plugins/ori-zigzag.so exists (or put its folder on ORISTUDIO_PLUGIN_PATH).
name: zigzag
plugin_paths: [build/plugins]
pattern:
  name: zigzag
  params: {n: 4, span: 4.0, height: 1.0}
materials:
  bar:    {law: linear-bar, k: 1.0}
  spring: {law: linear-spring, k: 0.025}
supports:
  - nodes: ends                     # both end nodes pinned
    fix: [x, y]
displacements:
  - nodes: middle                   # the centre joint is pushed down by 0.5
    value: {y: -0.5}
analysis:
  increments: 20
objective: stored-energy
output:
  dir: out/zigzag
  png: false
  plots: false
