// ori-test-noentry.so: a valid shared library that is not an OriStudio plugin (no manifest, no
// entry points: built with add_library instead of oristudio_add_plugin). Its static constructor
// writes TEST_CTOR_MARKER, so a test can tell that refusing it ran none of its code.
#include <cstdio>

namespace {
struct WritesMarker {
  WritesMarker() {
    if (std::FILE* f = std::fopen(TEST_CTOR_MARKER, "w")) {
      std::fputs("the static constructor of ori-test-noentry ran\n", f);
      std::fclose(f);
    }
  }
} writes_marker;
}  // namespace

extern "C" int test_noentry_something() { return 42; }
