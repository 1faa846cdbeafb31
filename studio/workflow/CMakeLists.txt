# studio/workflow: reading and checking a workflow (YAML, declared options, sections), calibration presets, named controls.
target_sources(oristudio_studio PRIVATE
  calibration.cpp
  controls.cpp
  design_problem.cpp
  design_sections.cpp
  ensemble_options.cpp
  options_reference.cpp
  scene_sections.cpp
  workflow.cpp
  workflow_options.cpp
  yaml_reader.cpp
)
