#pragma once
// Input validation shared by the VTU writer and the snapshot: a bad index would otherwise be
// an out-of-bounds read deep inside VTK. And the lookup of a colour field by name.
#include <string>

#include "oristudio/render/render.h"

namespace oristudio::render::detail {

/// Throws std::runtime_error (prefixed by `what`) unless `f` is self-consistent.
void check_frame(const Frame& f, const std::string& what);

/// Where a colour field lives (ColorMap::field).
enum class FieldTarget { None, PanelCells, PanelPoints, Lines };

/// Where `field` is in `f`: polygon_data, then point_data (panels, or the bars when there are no
/// panels), then line_data; None for "" and for a name the frame does not have.
FieldTarget field_target(const Frame& f, const std::string& field);

/// The values of `field` in `f` (point fields with several columns as their magnitude); empty
/// when the frame does not have it.
Eigen::VectorXd field_values(const Frame& f, const std::string& field);

}  // namespace oristudio::render::detail
