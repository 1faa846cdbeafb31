// test-good: a minimal, valid pattern plugin (two nodes, one bar) for the loader tests.
#include <oristudio/plugin.h>

namespace {
class TestGood : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.real("length", std::nullopt, "bar length (required)").greater_than(0);
    p.integer("count", 1, "unused integer with a default").at_least(1);
    return p;
  }
  explicit TestGood(const oristudio::ParamSet& p) : length_(p.real("length")) {}
  oristudio::Pattern generate() const override {
    oristudio::Pattern p;
    p.dim = 2;
    p.nodes.resize(2, 2);
    p.nodes << 0, 0, length_, 0;
    p.bars = {{0, 1, "bar"}};
    p.node_sets["ends"] = {0, 1};
    p.families = {"bar"};
    return p;
  }

 private:
  double length_;
};
}  // namespace

ORISTUDIO_REGISTER_PATTERN(TestGood, "test-good", "Loader test: a valid pattern plugin.");
