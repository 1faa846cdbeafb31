#pragma once
// The options of an `ensemble:` block (oristudio sweep, docs/ensembles.md) and of a workflow's
// `imperfection:` block (node coordinates perturbed, seeded). Declared like every other section
// (workflow_options.cpp mounts them): one declaration drives validation, docs/workflow-keys.md
// and summary.json `settings`.
#include <Eigen/Dense>

#include <string>
#include <vector>

#include "base/options.h"

namespace oristudio::studio {

/// One swept parameter: a --set key path and its values (a list, or a linear / log range).
struct EnsembleParameter {
  std::string key;                  ///< as --set takes it: pattern.params.h, materials.fold.k, ...
  std::vector<std::string> values;  ///< a list: the YAML scalars as written (numbers, names)
  bool range = false;               ///< from / to given instead of values
  double from = 0, to = 0;
  int count = 0;      ///< points of a range in a grid (0: not given)
  bool log = false;   ///< scale: log (geometric spacing; from, to > 0)
  std::string where;  ///< "file:line:col: ensemble.parameters[k]"
};

struct EnsembleOptions {
  int seed = 1;
  std::string sample = "grid";  ///< grid | lhs | halton | sobol
  int samples = 16;             ///< points of an lhs / halton / sobol sample
  bool multistart = false;
  int starts = 8;
  double tolerance = 1e-3;  ///< two optima are one within this fraction of each range
  bool imperfections = false;
  int copies = 20;
  double amplitude = 0.01;
  std::string distribution = "gaussian";
  std::string case_outputs = "minimal";       ///< minimal | full
  std::vector<EnsembleParameter> parameters;  ///< read by read_ensemble (structured)
  static const OptionSpecList<EnsembleOptions>& Declared();
  bool IsValid(std::string* error) const { return Declared().check(*this, error); }
};

struct ImperfectionOptions {
  double amplitude = 0;                   ///< 0: none
  std::string distribution = "gaussian";  ///< gaussian (standard deviation) | uniform (half width)
  int seed = 0;
  static const OptionSpecList<ImperfectionOptions>& Declared();
  bool IsValid(std::string* error) const { return Declared().check(*this, error); }
};

/// The offsets of an imperfection: #nodes x dim, each im.amplitude times a standard normal
/// (gaussian) or a uniform value in [-1, 1) (uniform), drawn from Rng(im.seed) node by node.
Eigen::MatrixXd imperfection_offsets(const ImperfectionOptions& im, int nodes, int dim);

}  // namespace oristudio::studio
