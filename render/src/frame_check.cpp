#include "frame_check.h"

#include <stdexcept>

namespace oristudio::render::detail {

void check_frame(const Frame& f, const std::string& what) {
  auto bad = [&](const std::string& msg) { throw std::runtime_error(what + ": " + msg); };
  const Eigen::Index n = f.points.rows();
  if (n > 0 && f.points.cols() != 3 && f.points.cols() != 2)
    bad("points must be #nodes x 3 (or x 2 for planar), got " + std::to_string(f.points.cols()) + " columns");
  for (size_t i = 0; i < f.lines.size(); ++i)
    for (int v : f.lines[i])
      if (v < 0 || v >= n)
        bad("bar " + std::to_string(i) + " references node " + std::to_string(v) + " of " + std::to_string(n));
  for (size_t i = 0; i < f.polygons.size(); ++i) {
    if (f.polygons[i].size() < 3) bad("polygon " + std::to_string(i) + " has fewer than 3 nodes");
    for (int v : f.polygons[i])
      if (v < 0 || v >= n)
        bad("polygon " + std::to_string(i) + " references node " + std::to_string(v) + " of " + std::to_string(n));
  }
  for (const auto& [name, m] : f.point_data)
    if (m.rows() != n || m.cols() < 1)
      bad("point_data '" + name + "' is " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) +
          ", expected " + std::to_string(n) + " rows");
  for (const auto& [name, v] : f.line_data)
    if (v.size() != static_cast<Eigen::Index>(f.lines.size()))
      bad("line_data '" + name + "' has " + std::to_string(v.size()) + " values for " + std::to_string(f.lines.size()) +
          " bars");
  for (const auto& [name, v] : f.polygon_data)
    if (v.size() != static_cast<Eigen::Index>(f.polygons.size()))
      bad("polygon_data '" + name + "' has " + std::to_string(v.size()) + " values for " +
          std::to_string(f.polygons.size()) + " polygons");
  if (!f.line_kinds.empty() && f.line_kinds.size() != f.lines.size())
    bad("line_kinds has " + std::to_string(f.line_kinds.size()) + " entries for " + std::to_string(f.lines.size()) +
        " bars");
}

FieldTarget field_target(const Frame& f, const std::string& field) {
  if (field.empty()) return FieldTarget::None;
  if (f.polygon_data.count(field)) return FieldTarget::PanelCells;
  if (f.point_data.count(field)) return FieldTarget::PanelPoints;
  if (f.line_data.count(field)) return FieldTarget::Lines;
  return FieldTarget::None;
}

Eigen::VectorXd field_values(const Frame& f, const std::string& field) {
  switch (field_target(f, field)) {
    case FieldTarget::PanelCells:
      return f.polygon_data.at(field);
    case FieldTarget::PanelPoints: {
      const Eigen::MatrixXd& m = f.point_data.at(field);
      return m.cols() == 1 ? Eigen::VectorXd(m.col(0)) : Eigen::VectorXd(m.rowwise().norm());
    }
    case FieldTarget::Lines:
      return f.line_data.at(field);
    case FieldTarget::None:
      break;
  }
  return {};
}

}  // namespace oristudio::render::detail
