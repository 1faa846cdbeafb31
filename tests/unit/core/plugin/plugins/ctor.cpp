// test-ctor, test-ctor-badver: a pattern plugin whose static constructor writes the file
// TEST_CTOR_MARKER (a compile definition) when the library is loaded, so a test can tell whether
// the loader ran any of the library's code. Built twice (tests/unit/core/plugin/CMakeLists.txt): with this
// OriStudio's API version, and with API version 999 (which must be refused before it runs).
#include <oristudio/plugin.h>

#include <cstdio>

namespace {
struct WritesMarker {
  WritesMarker() {
    if (std::FILE* f = std::fopen(TEST_CTOR_MARKER, "w")) {
      std::fputs("the static constructor of " TEST_CTOR_NAME " ran\n", f);
      std::fclose(f);
    }
  }
} writes_marker;

class TestCtor : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() { return {}; }
  explicit TestCtor(const oristudio::ParamSet&) {}
  oristudio::Pattern generate() const override { return {}; }
};
}  // namespace

ORISTUDIO_REGISTER_PATTERN(TestCtor, TEST_CTOR_NAME, "Loader test: its static constructor writes a marker file.");
