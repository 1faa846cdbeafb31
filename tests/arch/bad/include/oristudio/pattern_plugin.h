#pragma once
// Planted violations of tests/arch/plugin_headers.sh: a pattern plugin header that pulls in
// sparse matrices and the objective kind.
#include <Eigen/Sparse>

#include "oristudio/objective.h"
