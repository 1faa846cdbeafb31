#pragma once
// Shared by the importer tests (svg-file, obj-file): the plugin built as the host builds it,
// the message of a refused file, the model with linear laws, and a short push of the sheet.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "support/test_laws.h"
#include "model/model_builder.h"
#include "oristudio/plugin.h"
#include "path/solver.h"

namespace oristudio::test {

using Values = std::map<std::string, ParamValue>;

inline std::string data_path(const std::string& rel) {
  return std::string(ORISTUDIO_SOURCE_DIR) + "/tests/data/" + rel;
}

inline const PluginEntry& pattern_entry(const std::string& name) {
  for (const auto& e : detail::local_plugin_registry())
    if (name == e.name && e.kind == PluginKind::Pattern) return e;
  FAIL("pattern " << name << " is not registered");
  throw std::logic_error("unreachable");
}

// The pattern `name` made from `file` (a path under tests/data/) and `extra` parameters.
inline Pattern import_pattern(const std::string& name, const std::string& file, const Values& extra = {}) {
  const auto& e = pattern_entry(name);
  ParamSet p;
  p.set("file", file.empty() || file[0] == '/' ? file : data_path(file));
  for (const auto& kv : extra) p.set(kv.first, kv.second);
  std::string err;
  const bool ok = p.complete(e.params(), &err);
  INFO(err);
  REQUIRE(ok);
  return reinterpret_cast<PatternFactory>(e.factory)(p)->generate();
}

// The message of the std::invalid_argument the import throws.
inline std::string import_error(const std::string& name, const std::string& file, const Values& extra = {}) {
  try {
    import_pattern(name, file, extra);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  FAIL("importing " << file << " did not throw std::invalid_argument");
  return "";
}

inline double figure(const Pattern& p, const std::string& name) {
  for (const auto& f : p.report.figures)
    if (f.first == name) return f.second;
  FAIL("the import report has no figure " << name);
  return NAN;
}

inline Model linear_model(const Pattern& p, PanelScheme scheme = PanelScheme::N4B5) {
  std::map<std::string, FamilyLaw> laws;
  laws["bar"] = FamilyLaw{"test-bar", std::make_shared<TestLinearBar>(100.0), nullptr};
  laws["fold"] = FamilyLaw{"test-spring", nullptr, std::make_shared<TestLinearSpring>(0.1)};
  laws["bend"] = FamilyLaw{"test-spring", nullptr, std::make_shared<TestLinearSpring>(1.0)};
  ModelOptions o;
  o.panels = scheme;
  return build_model(p, laws, o);
}

// Pins the pattern's corners and moves node `node` by `dz` along z in a few increments.
inline PathResult push_a_little(const Pattern& p, int node, double dz, PanelScheme scheme = PanelScheme::N4B5) {
  const Model m = linear_model(p, scheme);
  BoundaryConditions bc;
  for (int c : p.node_sets.at("corners"))
    if (c != node)
      for (int d = 0; d < 3; ++d) bc.fixed.push_back(3 * c + d);
  bc.prescribed.push_back({3 * node + 2, dz});
  PathOptions o;
  o.increments = 5;
  o.stability = false;
  o.newton.residual_tolerance = 1e-8;
  o.newton.correction_tolerance = 1e-8;
  return solve_displacement_path(m, bc, o);
}

// The pattern node nearest to (x, y, z).
inline int nearest_node(const Pattern& p, const Eigen::Vector3d& x) {
  int best = 0;
  for (int v = 1; v < p.num_nodes(); ++v)
    if ((p.nodes.row(v).transpose() - x).norm() < (p.nodes.row(best).transpose() - x).norm()) best = v;
  return best;
}

}  // namespace oristudio::test
