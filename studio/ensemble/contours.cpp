#include "ensemble/contours.h"

#include <cmath>
#include <stdexcept>

namespace oristudio::studio {

namespace {

struct Corner {
  double x, y, f;
};

// Where the contour crosses the edge a-b (one corner above the level, the other not).
std::pair<double, double> crossing(const Corner& a, const Corner& b, double level) {
  const double t = (level - a.f) / (b.f - a.f);
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

void add(std::vector<ContourSegment>* out, std::pair<double, double> p, std::pair<double, double> q) {
  out->push_back({p.first, p.second, q.first, q.second});
}

// The segments of one cell, corners counter-clockwise c[0..3] from (x_i, y_j).
void cell_segments(const Corner (&c)[4], double level, std::vector<ContourSegment>* out) {
  int mask = 0;
  for (int k = 0; k < 4; ++k)
    if (c[k].f > level) mask |= 1 << k;
  if (mask == 0 || mask == 15) return;
  // Edge k joins corner k and corner k+1.
  const auto e = [&](int k) { return crossing(c[k], c[(k + 1) % 4], level); };
  if (mask == 5 || mask == 10) {
    // A saddle: the centre's value decides whether the two corners above are joined.
    const bool centre_above = (c[0].f + c[1].f + c[2].f + c[3].f) / 4 > level;
    const bool zero_above = mask == 5;
    if (centre_above == zero_above) {  // corners 0 and 2 (or 1 and 3) joined through the centre
      add(out, e(0), e(1));
      add(out, e(2), e(3));
    } else {
      add(out, e(3), e(0));
      add(out, e(1), e(2));
    }
    return;
  }
  // Otherwise exactly two edges change sign: join them.
  int edges[2], n = 0;
  for (int k = 0; k < 4; ++k)
    if (((mask >> k) & 1) != ((mask >> ((k + 1) % 4)) & 1)) edges[n++] = k;
  add(out, e(edges[0]), e(edges[1]));
}

}  // namespace

std::vector<ContourSegment> contour_segments(const std::vector<double>& x, const std::vector<double>& y,
                                             const std::vector<double>& f, double level) {
  const size_t nx = x.size(), ny = y.size();
  if (nx < 2 || ny < 2 || f.size() != nx * ny)
    throw std::invalid_argument("contour_segments: a grid of at least 2 x 2 with nx * ny values");
  std::vector<ContourSegment> out;
  for (size_t i = 0; i + 1 < nx; ++i)
    for (size_t j = 0; j + 1 < ny; ++j) {
      const Corner c[4] = {{x[i], y[j], f[i * ny + j]},
                           {x[i + 1], y[j], f[(i + 1) * ny + j]},
                           {x[i + 1], y[j + 1], f[(i + 1) * ny + j + 1]},
                           {x[i], y[j + 1], f[i * ny + j + 1]}};
      bool finite = true;
      for (const Corner& k : c) finite = finite && std::isfinite(k.f);
      if (finite) cell_segments(c, level, &out);
    }
  return out;
}

std::vector<double> contour_levels(double lo, double hi, int count) {
  std::vector<double> levels;
  if (!(hi > lo) || count < 1) return levels;
  for (int k = 1; k <= count; ++k) {
    const double v = lo + (hi - lo) * k / (count + 1);
    if (v == 0) continue;
    // Two significant digits; dividing by an exact power of ten keeps 0.25 exactly 0.25.
    const int e = static_cast<int>(std::floor(std::log10(std::abs(v)))) - 1;
    const double p = std::pow(10.0, std::abs(e));
    const double r = e < 0 ? std::round(v * p) / p : std::round(v / p) * p;
    if (r > lo && r < hi && (levels.empty() || r != levels.back())) levels.push_back(r);
  }
  return levels;
}

}  // namespace oristudio::studio
