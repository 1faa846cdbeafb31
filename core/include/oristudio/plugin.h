#pragma once
// The plugin API, all kinds at once: pattern generators (pattern_plugin.h), constitutive laws
// (law_plugin.h) and objectives (objective_plugin.h), each a small interface registered in one
// line and described by one parameter declaration (params.h). A plugin may include just its
// kind's header instead, and pulls in less (docs/plugins.md, "What a plugin includes").
#include "oristudio/law_plugin.h"
#include "oristudio/objective_plugin.h"
#include "oristudio/pattern_plugin.h"
