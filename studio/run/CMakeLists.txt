# studio/run: a run as a pipeline of steps over one RunContext, staged runs, checkpoints.
target_sources(oristudio_studio PRIVATE
  check_gradient.cpp
  checkpoint.cpp
  run.cpp
  staged_step.cpp
  steps.cpp
)
