// test-other: a bar law living next to test-good, to check that only requested libraries open.
#include <oristudio/plugin.h>

#include "support/test_laws.h"

namespace {
// The linear bar of the core tests, with a declared stiffness.
class TestOther : public oristudio::test::TestLinearBar {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("k", 1.0, "stiffness").at_least(0);
    return p;
  }
  explicit TestOther(const oristudio::ParamSet& p) : TestLinearBar(p.real("k")) {}
};
}  // namespace

ORISTUDIO_REGISTER_BAR_LAW(TestOther, "test-other", "Loader test: a bar law next to test-good.");
