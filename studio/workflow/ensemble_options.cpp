// The ensemble block's and the imperfection block's declarations, the parser of
// ensemble.parameters, and the imperfection's node offsets (ensemble_options.h).
#include "workflow/ensemble_options.h"

#include <cmath>

#include "common/sampling.h"
#include "workflow/workflow_sections.h"

namespace oristudio::studio {

const OptionSpecList<EnsembleOptions>& EnsembleOptions::Declared() {
  static const OptionSpecList<EnsembleOptions> d = [] {
    using E = EnsembleOptions;
    OptionSpecList<E> o;
    o.integer("seed", &E::seed, "the ensemble's seed: samples, starts and imperfections follow from it and the case id")
        .at_least(0);
    o.choice("sample", &E::sample,
             std::vector<std::pair<std::string, std::string>>{
                 {"grid", "grid"}, {"lhs", "lhs"}, {"halton", "halton"}, {"sobol", "sobol"}},
             "how the parameters combine: the full grid of their values, or `samples` points of a Latin hypercube, "
             "a (seeded, rotated) Halton sequence or a (seeded, digitally shifted) Sobol sequence over their ranges")
        .noun("sample");
    o.integer("samples", &E::samples,
              "points of an lhs, halton or sobol sample (sobol: a power of 2 keeps its balance)")
        .at_least(1)
        .at_most(1000000)
        .when([](const E& e) { return e.sample != "grid"; }, "sample: lhs, halton or sobol");
    o.boolean("multistart", &E::multistart,
              "restart the optimization from designs sampled (Latin hypercube) in the design bounds: true, or a "
              "mapping of its settings");
    o.integer("multistart.starts", &E::starts, "number of starts").at_least(1).at_most(1000000);
    o.real("multistart.tolerance", &E::tolerance,
           "two optima are one when their designs differ by at most this fraction of each variable's range")
        .greater_than(0)
        .at_most(1);
    o.boolean("imperfections", &E::imperfections,
              "copies of the workflow (with parameters: of each cell of the sweep) with its node coordinates "
              "perturbed (imperfection.*, seeded per copy): true, or a mapping of its settings");
    o.integer("imperfections.copies", &E::copies, "number of perturbed copies").at_least(1).at_most(1000000);
    o.real("imperfections.amplitude", &E::amplitude,
           "standard deviation (gaussian) or half width (uniform), in "
           "length units")
        .greater_than(0);
    o.choice("imperfections.distribution", &E::distribution,
             std::vector<std::pair<std::string, std::string>>{{"gaussian", "gaussian"}, {"uniform", "uniform"}},
             "distribution of each coordinate's offset")
        .noun("distribution");
    o.choice("case_outputs", &E::case_outputs,
             std::vector<std::pair<std::string, std::string>>{{"minimal", "minimal"}, {"full", "full"}},
             "each case's outputs: minimal (summary.json and CSV; no VTU, PNG or plots) or full (the workflow's "
             "output settings)")
        .noun("case output setting");
    return o;
  }();
  return d;
}

const OptionSpecList<ImperfectionOptions>& ImperfectionOptions::Declared() {
  static const OptionSpecList<ImperfectionOptions> d = [] {
    using I = ImperfectionOptions;
    OptionSpecList<I> o;
    o.real("amplitude", &I::amplitude,
           "perturb every coordinate of every pattern node by a seeded random offset of this size (0: none): "
           "standard deviation (gaussian) or half width (uniform), in length units")
        .at_least(0);
    o.choice("distribution", &I::distribution,
             std::vector<std::pair<std::string, std::string>>{{"gaussian", "gaussian"}, {"uniform", "uniform"}},
             "distribution of each offset")
        .noun("distribution")
        .when([](const I& i) { return i.amplitude > 0; }, "amplitude > 0");
    o.integer("seed", &I::seed, "seed of the offsets (the same seed, the same imperfection)")
        .at_least(0)
        .when([](const I& i) { return i.amplitude > 0; }, "amplitude > 0");
    return o;
  }();
  return d;
}

namespace {

// One entry of ensemble.parameters: {key, values} or {key, from, to, count, scale}.
void read_parameter(LoadState& s, const YAML::Node& e, const std::string& path) {
  EnsembleParameter p;
  p.where = s.r.where(e, path);
  const auto key = s.r.string(e["key"], path + ".key");
  if (!key) return;
  p.key = *key;
  if (p.key.rfind("ensemble", 0) == 0 || p.key.rfind("output", 0) == 0) {
    s.r.error(e["key"], path + ".key",
              "'" + p.key + "' cannot be swept (the ensemble block and the outputs are the ensemble's)");
    return;
  }
  if (e["values"] && (e["from"] || e["to"])) {
    s.r.error(e, path, "give either values (a list) or a range (from, to), not both");
    return;
  }
  if (e["values"]) {
    const YAML::Node v = e["values"];
    if (!v.IsSequence() || v.size() == 0) {
      s.r.error(v, path + ".values", "expected a non-empty list of values, got " + Reader::shown(v));
      return;
    }
    for (size_t k = 0; k < v.size(); ++k) {
      if (!v[k].IsScalar()) {
        s.r.error(v[k], path + ".values[" + std::to_string(k) + "]", "expected a value, got " + Reader::shown(v[k]));
        return;
      }
      p.values.push_back(v[k].Scalar());
    }
    if (e["count"] || e["scale"]) s.r.error(e, path, "count and scale belong to a range (from, to), not to values");
    s.w.ensemble.parameters.push_back(p);
    return;
  }
  if (!e["from"] || !e["to"]) {
    s.r.error(e, path, "give values (a list) or a range (from, to, and count for a grid)");
    return;
  }
  const auto from = s.r.real(e["from"], path + ".from"), to = s.r.real(e["to"], path + ".to");
  std::optional<long> count = 0;
  if (e["count"]) count = s.r.integer(e["count"], path + ".count", 1, 1000000);
  std::optional<std::string> scale = std::string("linear");
  if (e["scale"]) scale = s.r.choice(e["scale"], path + ".scale", {"linear", "log"}, "scale");
  if (!from || !to || !count || !scale) return;
  p.range = true;
  p.from = *from;
  p.to = *to;
  p.count = static_cast<int>(*count);
  p.log = *scale == "log";
  if (p.log && (p.from <= 0 || p.to <= 0)) {
    s.r.error(e, path, "a log range needs from > 0 and to > 0");
    return;
  }
  s.w.ensemble.parameters.push_back(p);
}

}  // namespace

void read_ensemble(LoadState& s) {
  const YAML::Node en = s.root["ensemble"];
  s.w.has_ensemble = en.IsDefined() && !en.IsNull();
  if (!s.w.has_ensemble || !en.IsMap()) return;
  for_entries(s, en["parameters"], "ensemble.parameters",
              [&](const YAML::Node& e, const std::string& path) { read_parameter(s, e, path); });
  EnsembleOptions& o = s.w.ensemble;
  const int kinds = !o.parameters.empty() + o.multistart + o.imperfections;
  if (kinds == 0)
    s.r.error(en, "ensemble", "an ensemble needs parameters (a sweep), multistart or imperfections");
  else if (o.multistart && kinds > 1)
    s.r.error(en, "ensemble",
              "multistart combines with neither parameters nor imperfections (parameters with imperfections is a "
              "sweep of imperfect copies)");
  if (o.multistart && s.root["design"].IsDefined() == false)
    s.r.error(en["multistart"], "ensemble.multistart", "multistart needs design variables (a design block)");
  if (o.sample == "grid") {
    for (size_t k = 0; k < o.parameters.size(); ++k)
      if (o.parameters[k].range && o.parameters[k].count == 0)
        s.r.raw(o.parameters[k].where + ": a range in a grid needs count (the number of values)");
  } else {
    for (size_t k = 0; k < o.parameters.size(); ++k)
      if (!o.parameters[k].range)
        s.r.raw(o.parameters[k].where + ": a sample (" + o.sample + ") needs a range (from, to)");
    if (o.parameters.size() > static_cast<size_t>(kHaltonMaxDim) && o.sample == "halton")
      s.r.error(en["parameters"], "ensemble.parameters", "a halton sample takes at most 16 parameters");
    if (o.parameters.size() > static_cast<size_t>(kSobolMaxDim) && o.sample == "sobol")
      s.r.error(en["parameters"], "ensemble.parameters", "a sobol sample takes at most 21 parameters");
  }
}

Eigen::MatrixXd imperfection_offsets(const ImperfectionOptions& im, int nodes, int dim) {
  Eigen::MatrixXd d(nodes, dim);
  Rng rng(static_cast<std::uint64_t>(im.seed));
  const bool gauss = im.distribution == "gaussian";
  // Row by row, x before y before z: the offsets of a node do not depend on the pattern's size.
  for (int i = 0; i < nodes; ++i)
    for (int c = 0; c < dim; ++c) d(i, c) = im.amplitude * (gauss ? rng.gaussian() : 2 * rng.uniform() - 1);
  return d;
}

}  // namespace oristudio::studio
