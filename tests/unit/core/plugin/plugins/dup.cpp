// test-dupa / test-dupb: two libraries (compiled from this file with TEST_DUP_OWN_NAME set to
// their own name) that both also register the plugin name "test-dup".
#include <oristudio/plugin.h>

#ifndef TEST_DUP_OWN_NAME
#error "define TEST_DUP_OWN_NAME"
#endif

namespace {
class TestDup : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() { return {}; }
  explicit TestDup(const oristudio::ParamSet&) {}
  oristudio::Pattern generate() const override { return {}; }
};
}  // namespace

ORISTUDIO_REGISTER_PATTERN(TestDup, TEST_DUP_OWN_NAME, "Loader test: own name of a duplicate library.");
ORISTUDIO_REGISTER_PATTERN(TestDup, "test-dup", "Loader test: a name registered by two libraries.");
