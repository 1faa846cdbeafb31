#pragma once
// Helpers shared by the plugin tests (tests/plugins/*_test.cpp): find a registered plugin and
// complete its parameters, create a pattern generator from parameter values, check its crease labels against the folded geometry
// and its jacobian() against central finite differences of generate().
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "model/elements.h"
#include "model/model_builder.h"
#include "oristudio/plugin.h"

namespace oristudio {
namespace test {

using Params = std::map<std::string, ParamValue>;

/// The registered plugin `name` of kind `kind` (compiled into the test); fails the test if absent.
inline const PluginEntry& find_plugin(const std::string& name, PluginKind kind) {
  for (const auto& e : detail::local_plugin_registry())
    if (name == e.name && e.kind == kind) return e;
  FAIL("plugin " << name << " is not registered");
  throw std::logic_error("unreachable");
}

inline const PluginEntry& find_pattern(const std::string& name) { return find_plugin(name, PluginKind::Pattern); }

/// Values `v` completed with the plugin's defaults; fails the test if the declaration refuses them.
inline ParamSet completed(const PluginEntry& e, const Params& v) {
  ParamSet p;
  for (const auto& kv : v) p.set(kv.first, kv.second);
  std::string err;
  const bool ok = p.complete(e.params(), &err);
  INFO(err);
  REQUIRE(ok);
  return p;
}

/// The generator `name` with parameters `v` (defaults for the rest).
inline std::unique_ptr<PatternGenerator> make_pattern(const std::string& name, const Params& v) {
  const auto& e = find_pattern(name);
  return reinterpret_cast<PatternFactory>(e.factory)(completed(e, v));
}

/// Dihedral angle of a hinge of a triangulation, with the hinge orientation triangulate() uses.
inline double hinge_angle(const Triangulation& tr, const HingeSpec& h) {
  return dihedral_angle(tr.nodes.row(h.j).transpose(), tr.nodes.row(h.k).transpose(), tr.nodes.row(h.i).transpose(),
                        tr.nodes.row(h.l).transpose(), nullptr, nullptr);
}

/// Every interior crease of a folded pattern: M must read theta > pi and V theta < pi under the
/// hinge orientation of triangulate(); both kinds occur; 'B' edges carry no hinge.
inline void check_mountain_valley(const Pattern& pat) {
  std::map<std::pair<int, int>, char> asg;
  for (const auto& e : pat.edges) asg[{std::min(e.a, e.b), std::max(e.a, e.b)}] = e.assignment;
  const auto tr = triangulate(pat, PanelScheme::N4B5);
  int m = 0, v = 0;
  for (const auto& h : tr.hinges) {
    if (h.family != "fold") continue;
    const auto key = std::make_pair(std::min(h.j, h.k), std::max(h.j, h.k));
    REQUIRE(asg.count(key));
    const double th = hinge_angle(tr, h);
    INFO("crease " << key.first << "-" << key.second << " '" << asg[key] << "' theta " << th);
    if (asg[key] == 'M') {
      CHECK(th > M_PI + 1e-6);
      ++m;
    } else {
      CHECK(asg[key] == 'V');
      CHECK(th < M_PI - 1e-6);
      ++v;
    }
  }
  CHECK(m > 0);
  CHECK(v > 0);
  for (const auto& e : pat.edges)
    if (e.assignment == 'B')
      for (const auto& h : tr.hinges)
        CHECK_FALSE((std::min(h.j, h.k) == std::min(e.a, e.b) && std::max(h.j, h.k) == std::max(e.a, e.b)));
}

/// Central differences of generate() in one real parameter.
inline Eigen::MatrixXd fd_jacobian(const std::string& name, Params p, const std::string& param, double h) {
  const double x = std::get<double>(p.at(param));
  p[param] = x + h;
  const Eigen::MatrixXd Xp = make_pattern(name, p)->generate().nodes;
  p[param] = x - h;
  const Eigen::MatrixXd Xm = make_pattern(name, p)->generate().nodes;
  return (Xp - Xm) / (2 * h);
}

/// jacobian() of the real parameters `names` equals central differences (step 1e-5) to 1e-7
/// relative; integer and unknown parameters are refused (the core then differentiates
/// numerically). Every named parameter must be set in `p`.
inline void check_jacobian(const std::string& name, const Params& p, const std::vector<std::string>& names) {
  const auto gen = make_pattern(name, p);
  PatternJacobian J;
  REQUIRE(gen->jacobian(names, &J));
  const int n = gen->generate().num_nodes();
  for (const auto& q : names) {
    INFO(name << " d/d" << q);
    REQUIRE(J.count(q));
    REQUIRE(J[q].rows() == n);
    REQUIRE(J[q].cols() == 3);
    const Eigen::MatrixXd fd = fd_jacobian(name, p, q, 1e-5);
    CHECK((J[q] - fd).cwiseAbs().maxCoeff() <= 1e-7 * std::max(1.0, fd.cwiseAbs().maxCoeff()));
  }
  PatternJacobian none;
  CHECK_FALSE(gen->jacobian({names.front(), "no_such_parameter"}, &none));
}

}  // namespace test
}  // namespace oristudio
