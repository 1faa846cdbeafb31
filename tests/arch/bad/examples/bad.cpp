#include "base/text.h"
#include "oristudio/pattern_plugin.h"
