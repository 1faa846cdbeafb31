#pragma once
// OriStudio public API version. Bump ORISTUDIO_API_VERSION whenever a public plugin interface
// (the headers of core/include/oristudio: plugin_registration.h, pattern_plugin.h, law_plugin.h,
// objective_plugin.h, objective_context.h and the structs they use) changes layout or meaning:
// the loader refuses plugins built against another value.
// 8: objectives read an ObjectiveContext view (objective_context.h), one header per plugin kind.
#define ORISTUDIO_API_VERSION 8
#define ORISTUDIO_VERSION_STRING "0.1.0"
