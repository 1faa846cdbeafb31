# core/src/design: design variables, the adjoint, objectives' context, constraints, the optimizer, staged continuation.
target_sources(oristudio_core PRIVATE
  adjoint.cpp
  constraints.cpp
  design.cpp
  energy_barrier.cpp
  objective_context.cpp
  optimize_design.cpp
  optimizer_options.cpp
  stages.cpp
)
