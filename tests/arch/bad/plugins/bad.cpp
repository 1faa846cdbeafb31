#include "../core/src/path/newton.h"
#include "path/solver.h"
#include <oristudio/objective_plugin.h>
