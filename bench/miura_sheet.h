#pragma once
// What the benchmarks share: MERLIN's Miura-ori sheets (pattern "miura", ConfigMiura's
// parameters) described in code, supports and loads by node id, process CPU time and log-log
// fits. Header-only; the benchmarks are programs, not tests.
#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <initializer_list>
#include <utility>
#include <vector>

#include "model/scene.h"

namespace oristudio {
namespace bench {

/// ConfigMiura(n, n, theta, a, b, gamma): node (i, j), i = 0..2n, j = 0..2n, has id
/// i * (2n + 1) + j (docs/patterns.md).
inline SceneDescription miura_sheet(int n, double theta, double a, double b, double gamma) {
  SceneDescription d;
  d.pattern = "miura";
  d.pattern_params.set("x_divs", static_cast<long>(n));
  d.pattern_params.set("y_divs", static_cast<long>(n));
  d.pattern_params.set("theta", theta);
  d.pattern_params.set("a", a);
  d.pattern_params.set("b", b);
  d.pattern_params.set("gamma", gamma);
  return d;
}

/// "5,10,20" as {5, 10, 20} (the --n argument of the benchmarks); false if an entry is not an
/// integer >= 1.
inline bool size_list(const std::string& text, std::vector<int>* sizes) {
  sizes->clear();
  std::stringstream ss(text);
  std::string t;
  while (std::getline(ss, t, ',')) {
    char* end = nullptr;
    const long n = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || *end != '\0' || n < 1 || n > 100000) return false;
    sizes->push_back(static_cast<int>(n));
  }
  return !sizes->empty();
}

inline int miura_node(int n, int i, int j) { return i * (2 * n + 1) + j; }

inline void add_material(SceneDescription& d, const char* family, const char* law,
                         std::initializer_list<std::pair<const char*, double>> params) {
  MaterialSpec m;
  m.family = family;
  m.law = law;
  for (const auto& p : params) m.params.set(p.first, p.second);
  d.materials.push_back(m);
}

inline NodeSelector node_ids(std::vector<int> ids) {
  NodeSelector s;
  s.kind = NodeSelector::Kind::Ids;
  s.ids = std::move(ids);
  return s;
}

inline void add_support(SceneDescription& d, std::vector<int> ids, std::vector<int> components) {
  SupportSpec s;
  s.nodes = node_ids(std::move(ids));
  s.components = std::move(components);
  d.supports.push_back(s);
}

/// The scaling benchmark's scene: a Miura sheet of n x n cells with the materials and the support
/// layout of workflows/merlin-miura5x5.yaml generalized to any n (node (0,0) fixed, the even nodes
/// of the edge x = 0 held in x and z, node (2n,0) in y and z, the even nodes of the edge x = 2n in
/// z), its centre node pushed down by `displacement`.
inline SceneDescription pushed_sheet(int n, double displacement) {
  SceneDescription d = miura_sheet(n, 60.0, 2.0, 2.0, 30.0);
  add_material(d, "bar", "ogden-bar", {{"E0", 1.0e4}, {"A", 0.1}});
  add_material(d, "fold", "enhanced-linear-spring", {{"k", 0.1}, {"theta1", 45.0}, {"theta2", 315.0}});
  add_material(d, "bend", "enhanced-linear-spring", {{"k", 1.0}, {"theta1", 45.0}, {"theta2", 315.0}});
  const int ny = 2 * n;
  auto id = [&](int i, int j) { return miura_node(n, i, j); };
  std::vector<int> left, right;
  for (int j = 2; j <= ny; j += 2) left.push_back(id(0, j));
  for (int j = 2; j <= ny; j += 2) right.push_back(id(2 * n, j));
  add_support(d, {id(0, 0)}, {0, 1, 2});
  add_support(d, left, {0, 2});
  add_support(d, {id(2 * n, 0)}, {1, 2});
  add_support(d, right, {2});
  DisplacementSpec push;
  push.nodes.kind = NodeSelector::Kind::Set;
  push.nodes.set = "centre";
  push.value[2] = -displacement;
  d.displacements.push_back(push);
  return d;
}

/// User + system CPU time of the process (all threads), seconds: on a loaded machine the
/// process's own work, where wall time also counts the other processes.
inline double cpu_seconds() {
  rusage r;
  getrusage(RUSAGE_SELF, &r);
  return r.ru_utime.tv_sec + r.ru_stime.tv_sec + 1e-6 * (r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

/// Least-squares slope of log(y) against log(x).
inline double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t m = x.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t k = 0; k < m; ++k) {
    const double lx = std::log(x[k]), ly = std::log(y[k]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

}  // namespace bench
}  // namespace oristudio
