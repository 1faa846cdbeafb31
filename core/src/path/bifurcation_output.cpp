// Bifurcation diagrams as output: the CSV table, the stability segments of the plots and the
// points of one step (bifurcation.h).
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "path/bifurcation.h"

namespace oristudio {

std::string to_csv(const BifurcationDiagram& d, bool include_state) {
  std::ostringstream o;
  o << "branch,parent,point,step,load_factor,displacement,energy,E_bar,E_spring,E_fold,E_bend,reaction,"
       "min_eigenvalue,stable";
  int n = 0;
  for (const auto& b : d.branches)
    if (!b.points.empty()) {
      n = static_cast<int>(b.points.front().u.size());
      break;
    }
  if (include_state)
    for (int i = 0; i < n; ++i) o << ",u" << i;
  o << "\n";
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof(buf), "%.17g", v);
    o << buf;
  };
  for (const auto& b : d.branches)
    for (size_t k = 0; k < b.points.size(); ++k) {
      const auto& p = b.points[k];
      o << b.id << "," << b.parent << "," << k << "," << p.step << ",";
      num(p.load_factor);
      o << ",";
      num(p.displacement);
      o << ",";
      num(p.energy.total());
      o << ",";
      num(p.energy.bar);
      o << ",";
      num(p.energy.spring);
      o << ",";
      num(p.energy.fold);
      o << ",";
      num(p.energy.bend);
      o << ",";
      num(p.reaction);
      o << ",";
      num(p.min_eigenvalue);
      o << "," << (p.stable ? 1 : 0);
      if (include_state)
        for (int i = 0; i < n; ++i) {
          o << ",";
          num(i < p.u.size() ? p.u[i] : std::nan(""));
        }
      o << "\n";
    }
  return o.str();
}

std::vector<DiagramSegment> stability_segments(const BifurcationDiagram& d, const std::string& quantity) {
  if (quantity != "energy" && quantity != "reaction")
    throw std::invalid_argument("stability_segments: quantity must be 'energy' or 'reaction', not '" + quantity + "'");
  const bool energy = quantity == "energy";
  std::vector<DiagramSegment> out;
  for (const auto& b : d.branches) {
    for (size_t k = 0; k < b.points.size(); ++k) {
      const auto& p = b.points[k];
      const double y = energy ? p.energy.total() : p.reaction;
      if (out.empty() || out.back().branch != b.id || out.back().stable != p.stable) {
        DiagramSegment s;
        s.branch = b.id;
        s.stable = p.stable;
        // Share the boundary point with the previous segment of this branch.
        if (k > 0) {
          const auto& q = b.points[k - 1];
          s.x.push_back(q.displacement);
          s.y.push_back(energy ? q.energy.total() : q.reaction);
        }
        out.push_back(s);
      }
      out.back().x.push_back(p.displacement);
      out.back().y.push_back(y);
    }
  }
  return out;
}

std::vector<std::pair<int, int>> points_at_step(const BifurcationDiagram& d, int step) {
  std::vector<std::pair<int, int>> r;
  for (const auto& b : d.branches) {
    if (b.points.empty()) continue;
    const int i = step - b.points.front().step;
    if (i >= 0 && i < static_cast<int>(b.points.size()) && b.points[i].step == step) r.emplace_back(b.id, i);
  }
  return r;
}

}  // namespace oristudio
