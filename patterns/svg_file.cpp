// svg-file: an SVG crease pattern drawn with Origami Simulator's colours, as a face-based 3D
// sheet in z = 0 (docs/import.md). SVG++ reads the drawing (svg_reader.cpp), CGAL's exact
// arrangement makes the faces (crease_graph.cpp), the shared builder the pattern (face_sheet.h).
//
// Rules (Origami Simulator's, js/pattern.js):
//   stroke #000000 boundary (B), #ff0000 mountain (M), #0000ff valley (V), #ffff00 facet (F),
//   #ff00ff undriven crease (U), #00ff00 cut (C); any other stroke: the element is dropped with a
//   warning. Target fold angle = opacity x stroke-opacity x 180 degrees (mountain negative);
//   facets 0, others none. Model coordinates: (x, -y) x scale (the drawing seen from +z).
#include <oristudio/pattern_plugin.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "crease_graph.h"
#include "face_sheet.h"
#include "import_file.h"
#include "svg_reader.h"

namespace {

using oristudio::patterns::CreaseSegment;
using oristudio::patterns::message_number;
using oristudio::patterns::SvgStroke;
using Vec2 = Eigen::Vector2d;

std::string hex(const SvgStroke& s) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", s.r, s.g, s.b);
  return buf;
}

// Origami Simulator's colours (exact values, as its typeForStroke compares them).
char assignment_of(const SvgStroke& s) {
  if (s.paint != SvgStroke::Paint::Color) return 0;
  struct Colour {
    int r, g, b;
    char a;
  };
  static const Colour kColours[] = {{0, 0, 0, 'B'},   {255, 0, 0, 'M'},   {0, 0, 255, 'V'},
                                    {0, 255, 0, 'C'}, {255, 255, 0, 'F'}, {255, 0, 255, 'U'}};
  for (const auto& c : kColours)
    if (s.r == c.r && s.g == c.g && s.b == c.b) return c.a;
  return 0;
}

// Origami Simulator's order of reading (its merge keeps the first point and the first line).
int priority(char a) { return static_cast<int>(std::string("BMVCFU").find(a)); }

struct Options {
  std::string file;
  double scale = 1, merge_tolerance = 3, curve_tolerance = 1;
  bool fold_angle_rest = false;
};

class SvgImport {
 public:
  explicit SvgImport(Options o) : o_(std::move(o)) {}

  oristudio::Pattern read() {
    const std::string text = oristudio::patterns::read_import_file(o_.file);
    const auto drawing = oristudio::patterns::read_svg(o_.file, text, o_.curve_tolerance);
    warnings_ = drawing.not_read;
    dropped_elements_ = static_cast<int>(drawing.not_read.size());
    collect(drawing);
    oristudio::patterns::CreaseGraphInput in;
    in.file = o_.file;
    in.segments = segments_;
    in.sources = sources_;
    in.merge_tolerance = o_.merge_tolerance;
    in.show = [](const Vec2& p) { return "(" + message_number(p.x()) + ", " + message_number(-p.y()) + ")"; };
    if (segments_.empty())
      fail("no crease line found: " +
           std::string(drawing.strokes.empty() ? "the file has no path, line, rect, polygon or "
                                                 "polyline element"
                                               : "no element has one of Origami Simulator's "
                                                 "stroke colours") +
           (drawing.has_style_sheet ? " (the file's <style> sheet is not read: export with presentation attributes)"
                                    : ""));
    const auto graph = oristudio::patterns::build_crease_graph(in);
    return make_pattern(graph);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw std::invalid_argument(o_.file + ": " + why); }

  // Drawn elements -> straight pieces with their assignment, in Origami Simulator's order.
  void collect(const oristudio::patterns::SvgDrawing& drawing) {
    std::map<std::string, std::pair<int, std::string>> unknown;  // colour -> count, first element
    for (const auto& s : drawing.strokes) {
      const char a = assignment_of(s);
      if (!a) {
        const std::string colour = s.paint == SvgStroke::Paint::None    ? "none"
                                   : s.paint == SvgStroke::Paint::Color ? hex(s)
                                                                        : "currentColor or a url() paint";
        auto& u = unknown[colour];
        if (u.first++ == 0) u.second = s.element.name();
        ++dropped_elements_;
        continue;
      }
      if (o_.fold_angle_rest && (a == 'M' || a == 'V') && !(s.opacity < 1))
        fail(
            s.element.name() +
            ": opacity 1 means a target fold angle of 180 degrees, and rest_angles: fold-angle "
            "needs |angle| < 180 (the panels would lie on each other): lower its opacity or use rest_angles: geometry");
      double angle = std::numeric_limits<double>::quiet_NaN();
      if (a == 'M' || a == 'V') angle = (a == 'M' ? -180.0 : 180.0) * s.opacity;
      if (a == 'F') angle = 0;
      const int source = static_cast<int>(sources_.size());
      sources_.push_back(s.element.name());
      const size_t before = segments_.size();
      for (const auto& pl : s.polylines) add_polyline(pl, a, angle, source);
      if (segments_.size() == before) {
        warnings_.push_back(s.element.name() + " draws no line (dropped)");
        ++dropped_elements_;
      } else {
        ++elements_;
      }
    }
    for (const auto& [colour, u] : unknown)
      warnings_.push_back(std::to_string(u.first) + " element(s) with stroke " + colour +
                          " dropped (first: " + u.second +
                          "): not one of Origami Simulator's colours #000000 boundary, #ff0000 mountain, #0000ff "
                          "valley, #ffff00 facet, #ff00ff undriven, #00ff00 cut" +
                          (drawing.has_style_sheet && colour == "none"
                               ? " (the file's <style> sheet is not read: export with presentation attributes)"
                               : ""));
    std::stable_sort(segments_.begin(), segments_.end(), [](const CreaseSegment& p, const CreaseSegment& q) {
      return priority(p.assignment) < priority(q.assignment);
    });
  }

  void add_polyline(const oristudio::patterns::SvgPolyline& pl, char a, double angle, int source) {
    auto add = [&](size_t i, size_t j) {
      CreaseSegment c;
      c.a = Vec2(pl.points[i].x(), -pl.points[i].y());
      c.b = Vec2(pl.points[j].x(), -pl.points[j].y());
      c.a_curve = pl.curve[i];
      c.b_curve = pl.curve[j];
      c.assignment = a;
      c.fold_angle_deg = angle;
      c.source = source;
      if (c.a != c.b) segments_.push_back(c);
    };
    for (size_t k = 0; k + 1 < pl.points.size(); ++k) add(k, k + 1);
    if (pl.closed && pl.points.size() > 2) add(pl.points.size() - 1, 0);
  }

  oristudio::Pattern make_pattern(const oristudio::patterns::CreaseGraph& g) {
    std::vector<Eigen::Vector3d> x;
    for (const auto& p : g.vertices) x.emplace_back(o_.scale * p.x(), o_.scale * p.y(), 0.0);
    oristudio::Pattern p = oristudio::patterns::make_sheet(x, g.faces, g.edges, o_.fold_angle_rest);
    std::map<char, int> by;
    for (const auto& e : g.edges) by[e.assignment]++;
    auto& r = p.report;
    r.figures = {{"elements", elements_},
                 {"segments", static_cast<double>(segments_.size())},
                 {"vertices", static_cast<double>(g.vertices.size())}};
    for (char a : std::string("BMVFUC")) r.figures.push_back({std::string("edges.") + a, by[a]});
    r.figures.insert(r.figures.end(), {{"faces", static_cast<double>(g.faces.size())},
                                       {"merged_vertices", g.merged_vertices},
                                       {"crossings", g.crossings},
                                       {"joined_ends", g.joined_ends},
                                       {"straightened_vertices", g.straightened},
                                       {"dropped_elements", dropped_elements_},
                                       {"dropped_segments", g.dropped_segments}});
    r.warnings = warnings_;
    for (const auto& w : g.warnings) r.warnings.push_back(o_.file + ": " + w);
    for (size_t k = 0; k < warnings_.size(); ++k) r.warnings[k] = o_.file + ": " + warnings_[k];
    return p;
  }

  Options o_;
  std::vector<CreaseSegment> segments_;
  std::vector<std::string> sources_;
  std::vector<std::string> warnings_;
  int elements_ = 0, dropped_elements_ = 0;
};

class SvgFile : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.string("file", std::nullopt,
             "path of the .svg file (Origami Simulator's colours); in a workflow, a relative path is taken "
             "relative to the workflow file")
        .path();
    p.real("scale", 1.0, "model length per SVG user unit (the drawing's x right, y up in the model)").greater_than(0);
    p.real("merge_tolerance", 3.0,
           "SVG user units: end points closer than this are one vertex, and a line end this close to another line "
           "joins it (Origami Simulator's vertTol, default 3)")
        .at_least(0);
    p.real("curve_tolerance", 1.0,
           "SVG user units: curves (Bezier, arcs) become polylines within this distance of the curve")
        .greater_than(0);
    p.string("rest_angles", std::string("geometry"),
             "fold rest angles: 'geometry' = flat (the drawing), 'fold-angle' = pi - the target angle the stroke "
             "opacity gives (opacity 1 = 180 degrees)")
        .choices({"geometry", "fold-angle"});
    return p;
  }

  explicit SvgFile(const oristudio::ParamSet& p) {
    Options o;
    o.file = p.string("file");
    if (o.file.empty()) throw std::invalid_argument("svg-file: file is empty: give the path of an .svg file");
    o.scale = p.real("scale");
    o.merge_tolerance = p.real("merge_tolerance");
    o.curve_tolerance = p.real("curve_tolerance");
    o.fold_angle_rest = p.string("rest_angles") == "fold-angle";
    pattern_ = SvgImport(o).read();
  }

  oristudio::Pattern generate() const override { return pattern_; }

 private:
  oristudio::Pattern pattern_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(
    SvgFile, "svg-file",
    "An SVG crease pattern in Origami Simulator's colours (black boundary, red mountain, blue "
    "valley, yellow facet, magenta undriven, green cut) as a bar-and-hinge sheet; node sets all, "
    "boundary, interior, corners.");
