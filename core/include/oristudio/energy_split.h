#pragma once
// The energy of a state split by where the model stores it (bars, planar springs, folds, bends).

namespace oristudio {

/// Energy of a state split by bucket (Family::bucket).
struct EnergySplit {
  double bar = 0, spring = 0, fold = 0, bend = 0;
  double total() const { return bar + spring + fold + bend; }
};

}  // namespace oristudio
