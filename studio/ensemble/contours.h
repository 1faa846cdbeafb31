#pragma once
// Contour lines of a field sampled on a regular grid (marching squares), for the barrier contours
// of an ensemble's two-parameter verdict map (docs/ensembles.md). No VTK here: the render layer
// draws the segments.
#include <vector>

namespace oristudio::studio {

/// One straight piece of a contour line, from (x0, y0) to (x1, y1).
struct ContourSegment {
  double x0, y0, x1, y1;
};

/// The contour f = level of a field on the grid x (nx increasing abscissae) by y (ny increasing
/// ordinates), by marching squares with linear interpolation along cell edges.
/// Inputs:
///   x, y   grid lines, sizes nx >= 2 and ny >= 2
///   f      nx * ny values, f[i * ny + j] at (x[i], y[j]) (the last parameter fastest, as an
///          ensemble grid numbers its cases); NaN for no value: a cell with a NaN corner has no
///          contour
///   level  the contour value
/// Output: the segments, in no particular order (a saddle cell, two opposite corners above, is
/// split by the average of its four corners).
std::vector<ContourSegment> contour_segments(const std::vector<double>& x, const std::vector<double>& y,
                                             const std::vector<double>& f, double level);

/// `count` contour levels spread evenly inside (lo, hi), each rounded to two significant digits
/// (readable labels); fewer when rounding makes two equal. Empty when hi <= lo.
std::vector<double> contour_levels(double lo, double hi, int count);

}  // namespace oristudio::studio
