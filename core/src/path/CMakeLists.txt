# core/src/path: Newton, path methods (displacement, load), stability, stable tracking, critical points, bifurcation.
target_sources(oristudio_core PRIVATE
  bifurcation.cpp
  bifurcation_options.cpp
  bifurcation_output.cpp
  critical_point.cpp
  displacement_path.cpp
  load_path.cpp
  newton.cpp
  path_method.cpp
  path_options.cpp
  solve_context.cpp
  solver.cpp
  stability.cpp
  stable_tracking.cpp
)
