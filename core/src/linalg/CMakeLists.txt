# core/src/linalg: sparse linear solvers: Eigen, CHOLMOD, MUMPS LDL' with the inertia.
target_sources(oristudio_core PRIVATE
  linear_solver.cpp
  mumps_ldlt.cpp
)
