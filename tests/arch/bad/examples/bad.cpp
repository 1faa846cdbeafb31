#include "oristudio/text.h"
#include "oristudio/pattern_plugin.h"
