#include "../core/src/newton.h"
#include <oristudio/solver.h>
#include <oristudio/objective_plugin.h>
