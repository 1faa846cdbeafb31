// test-same: one library copied into two folders of the search path (same file name twice).
#include <oristudio/plugin.h>

namespace {
class TestSame : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() { return {}; }
  explicit TestSame(const oristudio::ParamSet&) {}
  oristudio::Pattern generate() const override { return {}; }
};
}  // namespace

ORISTUDIO_REGISTER_PATTERN(TestSame, "test-same", "Loader test: found twice on the path.");
