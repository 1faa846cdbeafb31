// test-badver: built with oristudio_add_plugin(... API_VERSION 999): the loader must refuse it.
#include <oristudio/plugin.h>

namespace {
class TestBadVersion : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() { return {}; }
  explicit TestBadVersion(const oristudio::ParamSet&) {}
  oristudio::Pattern generate() const override { return {}; }
};
}  // namespace

ORISTUDIO_REGISTER_PATTERN(TestBadVersion, "test-badver", "Loader test: reports API version 999.");
