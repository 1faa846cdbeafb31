#pragma once
// The line chart of render_plot(), shared with the profile beside a sequence's frames.
#include <string>
#include <vector>

#include "oristudio/render/render.h"

class vtkChartXY;

namespace oristudio::render::detail {

/// Throws std::runtime_error (prefixed by `what`) on a series with unequal x and y, an unknown
/// style or an unknown marker.
void check_series(const std::vector<Series>& series, const std::string& what);

/// Draws `series` into `chart` as render_plot() does, for an area of options.width x height
/// pixels (fonts, padding, legend placement).
void fill_chart(vtkChartXY* chart, const std::vector<Series>& series, const PlotOptions& options);

}  // namespace oristudio::render::detail
