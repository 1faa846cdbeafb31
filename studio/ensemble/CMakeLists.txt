# studio/ensemble: sweeps over cases, serial or on MPI ranks, their tables, contours and plots.
target_sources(oristudio_studio PRIVATE
  contours.cpp
  ensemble.cpp
  ensemble_plan.cpp
  ensemble_results.cpp
  mpi_session.cpp
)
# Backed by the render layer: compiled only with it.
if(TARGET oristudio_render)
  target_sources(oristudio_studio PRIVATE ensemble_plots.cpp)
endif()
