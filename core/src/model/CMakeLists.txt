# core/src/model: the model: bars, hinges, dihedral angles, element kernels, triangulation, boundary conditions, scenes, calibration.
target_sources(oristudio_core PRIVATE
  boundary.cpp
  dihedral.cpp
  elements.cpp
  merlin2_auto.cpp
  model.cpp
  model_builder.cpp
  model_check.cpp
  scene.cpp
  triangulate.cpp
)
