#pragma once
// SVG crease-pattern files as drawn strokes: the svg-file pattern's reader (docs/import.md).
// XML by rapidxml_ns, SVG by SVG++ (both Debian's libsvgpp-dev): path data, basic shapes,
// transforms, colours and `style` attributes are SVG++'s; this reader keeps, per drawn element,
// its stroke colour and opacity and its geometry as polylines in root user units (y down).
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace oristudio::patterns {

/// Where a drawn element is, for messages: `<path id="outline">` at line 12, or the 5th
/// `<line>` (number 5) at line 17.
struct SvgElement {
  std::string tag;
  std::string id;
  int number = 0;            ///< 1-based count among the file's elements of this tag
  size_t line = 0;           ///< 1-based line of the start tag
  std::string name() const;  ///< "<path id=\"outline\"> (line 12)" or "<line> no. 5 (line 17)"
};

/// One subpath after transforms. curve[k]: point k lies on a curve (made by flattening it, or
/// an end of a curve piece); such points are never removed as redundant.
struct SvgPolyline {
  std::vector<Eigen::Vector2d> points;
  std::vector<bool> curve;
  bool closed = false;
};

/// A drawn element: stroke (as SVG++ parsed it) and geometry.
struct SvgStroke {
  SvgElement element;
  enum class Paint { Color, None, Other } paint = Paint::None;  ///< Other: currentColor, url(...)
  int r = 0, g = 0, b = 0;                                      ///< Paint::Color: sRGB bytes
  double opacity = 1;  ///< the element's opacity times its (inherited) stroke-opacity
  std::vector<SvgPolyline> polylines;
};

struct SvgDrawing {
  std::vector<SvgStroke> strokes;     ///< in document order
  std::vector<std::string> not_read;  ///< warnings: elements that are drawn but not read
  bool has_style_sheet = false;       ///< a <style> element (its CSS rules are not applied)
};

/// Reads `text` (the content of `file`, used in messages). Cubic and quadratic Bezier curves are
/// flattened so that the polyline is within `curve_tolerance` (root user units) of the curve;
/// elliptical arcs are first turned into cubic Beziers of at most 90 degrees by SVG++.
/// Throws std::invalid_argument "<file>: line L: ..." on malformed XML or SVG.
SvgDrawing read_svg(const std::string& file, const std::string& text, double curve_tolerance);

}  // namespace oristudio::patterns
