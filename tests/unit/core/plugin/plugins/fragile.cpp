// test-fragile-spring: a linear rotational spring that breaks once its stiffness exceeds
// k_break (its energy becomes non-finite, as a law evaluated outside its range would), so a
// staged run that schedules k past k_break has a diverging stage (tests/cli/cli_errors_test.cpp).
#include <oristudio/plugin.h>

#include <limits>

#include "support/test_laws.h"

namespace {
// The linear spring of the core tests, broken above k_break.
class FragileSpring : public oristudio::test::TestLinearSpring {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("k", std::nullopt, "stiffness").at_least(0);
    p.real("k_break", std::nullopt, "above this stiffness the spring breaks (non-finite energy)").greater_than(0);
    return p;
  }
  explicit FragileSpring(const oristudio::ParamSet& p)
      : TestLinearSpring(p.real("k") > p.real("k_break") ? std::numeric_limits<double>::quiet_NaN() : p.real("k")) {}
};
}  // namespace

ORISTUDIO_REGISTER_SPRING_LAW(FragileSpring, "test-fragile-spring",
                              "Test law: a linear spring whose energy is non-finite once k > k_break.");
