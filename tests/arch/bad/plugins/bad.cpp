#include "../core/src/newton.h"
#include <oristudio/plugin.h>
