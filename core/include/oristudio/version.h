#pragma once
// OriStudio public API version. Bump ORISTUDIO_API_VERSION whenever a public plugin interface
// (plugin.h, pattern.h, law.h, objective.h and the structs they use) changes layout or meaning:
// the loader refuses plugins built against another value.
#define ORISTUDIO_API_VERSION 7
#define ORISTUDIO_VERSION_STRING "0.1.0"
