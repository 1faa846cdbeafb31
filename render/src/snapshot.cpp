// Off-screen PNG of one deformed bar-and-hinge frame, the bounds and field ranges of sequences.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "frame_check.h"
#include "oristudio/render/render.h"

namespace oristudio::render {
namespace {

double z_of(const Eigen::MatrixXd& p, Eigen::Index i) { return p.cols() > 2 ? p(i, 2) : 0.0; }

}  // namespace

std::vector<double> frames_bounds(const std::vector<Frame>& frames) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> b{inf, -inf, inf, -inf, inf, -inf};
  bool any = false;
  for (const auto& f : frames)
    for (Eigen::Index i = 0; i < f.points.rows(); ++i) {
      const double p[3] = {f.points(i, 0), f.points.cols() > 1 ? f.points(i, 1) : 0.0, z_of(f.points, i)};
      for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(p[k])) continue;  // one diverged node must not hide the rest
        b[2 * k] = std::min(b[2 * k], p[k]);
        b[2 * k + 1] = std::max(b[2 * k + 1], p[k]);
        any = true;
      }
    }
  if (!any) return {};
  return b;
}

std::array<double, 2> field_range(const std::vector<Frame>& frames, const std::string& field) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& f : frames) {
    const Eigen::VectorXd v = detail::field_values(f, field);
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (std::isfinite(v[i])) lo = std::min(lo, v[i]), hi = std::max(hi, v[i]);
  }
  if (!(lo <= hi)) return {0, 0};
  return {lo, hi};
}

void render_snapshot(const Frame& frame, const SnapshotOptions& options, const std::string& png) {
  const std::string what = "render_snapshot('" + png + "')";
  detail::check_frame(frame, what);
  try {
    SequenceRenderer(frame, options).render(frame, png);
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    throw std::runtime_error(m.rfind("render:", 0) == 0 ? what + m.substr(6) : m);
  }
}

}  // namespace oristudio::render
