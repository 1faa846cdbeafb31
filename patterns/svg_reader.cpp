// The svg-file pattern's reader: rapidxml_ns parses the XML, SVG++ the SVG (path data, basic
// shapes as paths, transforms, colours, `style`), this file keeps the strokes (svg_reader.h).
#include "svg_reader.h"

#include <rapidxml_ns/rapidxml_ns.hpp>
#include <svgpp/policy/xml/rapidxml_ns.hpp>
#include <svgpp/svgpp.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>

#include "import_file.h"

namespace oristudio::patterns {

std::string SvgElement::name() const {
  std::string s = "<" + tag + (id.empty() ? "> no. " + std::to_string(number) : " id=\"" + id + "\">");
  return s + " (line " + std::to_string(line) + ")";
}

namespace {

namespace tag = svgpp::tag;
using XmlNode = const rapidxml_ns::xml_node<>*;
using Vec2 = Eigen::Vector2d;
using Matrix = boost::array<double, 6>;  // SVG's [a b c d e f]: x' = a x + c y + e, y' = b x + d y + f

const char* const kSvgNamespace = "http://www.w3.org/2000/svg";

// Flattening is bounded per Bezier piece (16 halvings, 2^16 points), but not by the file's size:
// an arc drawn to a far end is scaled up to reach it (SVG 1.1, F.6.6), so a few bytes of path
// data can ask for up to 2^18 points and a long path for hundreds of millions. The whole
// drawing gets this many inner points, far more than any crease pattern needs at a sensible
// tolerance (a panel may have 1 000 vertices: core/src/model/triangulate.cpp); the element that goes
// beyond is named.
constexpr size_t kMaxCurvePoints = 100000;

Matrix compose(const Matrix& m, const Matrix& n) {  // m * n (n applied first)
  return {{m[0] * n[0] + m[2] * n[1], m[1] * n[0] + m[3] * n[1], m[0] * n[2] + m[2] * n[3], m[1] * n[2] + m[3] * n[3],
           m[0] * n[4] + m[2] * n[5] + m[4], m[1] * n[4] + m[3] * n[5] + m[5]}};
}

Vec2 apply(const Matrix& m, const Vec2& p) {
  return {m[0] * p.x() + m[2] * p.y() + m[4], m[1] * p.x() + m[3] * p.y() + m[5]};
}

std::string local_name(XmlNode n) { return std::string(n->local_name(), n->local_name_size()); }

bool in_svg_namespace(XmlNode n) {
  return n->namespace_uri_size() == std::strlen(kSvgNamespace) &&
         std::strncmp(n->namespace_uri(), kSvgNamespace, n->namespace_uri_size()) == 0;
}

// State shared by every context of one document.
struct Document {
  const char* base = nullptr;       // start of the parsed buffer
  std::vector<size_t> line_starts;  // offsets of line starts in the text
  std::map<XmlNode, int> number;    // per element: its 1-based count among its tag
  double tolerance = 0;
  size_t curve_points = 0;  // inner points flattening has made so far, in the whole drawing
  std::vector<SvgStroke>* out = nullptr;
  std::string current;  // the element being read, for messages

  SvgElement element(XmlNode n) const {
    SvgElement e;
    e.tag = local_name(n);
    if (const auto* a = n->first_attribute("id")) e.id.assign(a->value(), a->value_size());
    auto it = number.find(n);
    e.number = it == number.end() ? 0 : it->second;
    const size_t offset = static_cast<size_t>(n->name() - base);
    e.line =
        static_cast<size_t>(std::upper_bound(line_starts.begin(), line_starts.end(), offset) - line_starts.begin());
    return e;
  }
};

// svg, g, a, switch: the inherited paint and the current transformation matrix.
class BaseContext {
 public:
  explicit BaseContext(Document& d) : doc_(&d) {}
  BaseContext(const BaseContext& parent, XmlNode node)
      : doc_(parent.doc_),
        ctm_(parent.ctm_),
        paint_(parent.paint_),
        rgb_(parent.rgb_),
        stroke_opacity_(parent.stroke_opacity_) {
    doc_->current = doc_->element(node).name();
  }
  void on_exit_element() {}

  void transform_matrix(const Matrix& m) { ctm_ = compose(ctm_, m); }

  void set(tag::attribute::stroke, tag::value::none) { paint_ = SvgStroke::Paint::None; }
  void set(tag::attribute::stroke, tag::value::currentColor) { paint_ = SvgStroke::Paint::Other; }
  void set(tag::attribute::stroke, tag::value::inherit) {}
  void set(tag::attribute::stroke, int color, tag::skip_icc_color = tag::skip_icc_color()) {
    paint_ = SvgStroke::Paint::Color;
    rgb_ = color;
  }
  // url(...) paints (gradients, patterns), with or without a fallback: not a crease colour.
  template <class... Rest>
  void set(tag::attribute::stroke, tag::iri_fragment, Rest&&...) {
    paint_ = SvgStroke::Paint::Other;
  }
  template <class IRI, class... Rest,
            class = std::enable_if_t<!std::is_same<std::decay_t<IRI>, tag::iri_fragment>::value &&
                                     !std::is_same<std::decay_t<IRI>, int>::value>>
  void set(tag::attribute::stroke, IRI const&, Rest&&...) {
    paint_ = SvgStroke::Paint::Other;
  }

  void set(tag::attribute::stroke_opacity, double v) { stroke_opacity_ = std::clamp(v, 0.0, 1.0); }
  void set(tag::attribute::stroke_opacity, tag::value::inherit) {}
  void set(tag::attribute::opacity, double v) { opacity_ = std::clamp(v, 0.0, 1.0); }
  void set(tag::attribute::opacity, tag::value::inherit) {}

 protected:
  Document* doc_;
  Matrix ctm_{{1, 0, 0, 1, 0, 0}};
  SvgStroke::Paint paint_ = SvgStroke::Paint::None;  // SVG's initial stroke is none
  int rgb_ = 0;
  double stroke_opacity_ = 1;  // inherited
  double opacity_ = 1;         // not inherited (Origami Simulator reads the element's own)
};

// path, line, rect, polygon, polyline (SVG++ turns the basic shapes into path events).
class ShapeContext : public BaseContext {
 public:
  ShapeContext(const BaseContext& parent, XmlNode node) : BaseContext(parent, node), element_(doc_->element(node)) {}

  void path_move_to(double x, double y, tag::coordinate::absolute) {
    subpaths_.push_back(Subpath{Vec2(x, y), {}, false});
  }
  void path_line_to(double x, double y, tag::coordinate::absolute) {
    current().pieces.push_back(Piece{false, {}, {}, Vec2(x, y)});
  }
  void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y, tag::coordinate::absolute) {
    current().pieces.push_back(Piece{true, Vec2(x1, y1), Vec2(x2, y2), Vec2(x, y)});
  }
  // SVG 1.1, F.6.2: an arc whose ends coincide is omitted, one with a zero radius is a line,
  // the radii are taken as absolute values. SVG++'s own conversion skips these rules and, with
  // coincident ends, divides zero by zero (NaN angles, then an undefined NaN-to-int cast in its
  // arc_to_bezier: found by fuzz_svg), so arcs come here and use its two utilities after them.
  void path_elliptical_arc_to(double rx, double ry, double rotation, bool large_arc, bool sweep, double x, double y,
                              tag::coordinate::absolute) {
    const Vec2 from = current_point(), to(x, y);
    if (from == to) return;
    rx = std::fabs(rx);
    ry = std::fabs(ry);
    if (rx == 0 || ry == 0) return path_line_to(x, y, tag::coordinate::absolute());
    const double phi = rotation * M_PI / 180;
    double cx, cy, theta1, theta2;
    svgpp::arc_endpoint_to_center(from.x(), from.y(), x, y, rx, ry, phi, large_arc, sweep, cx, cy, theta1, theta2);
    if (sweep && theta2 < theta1) theta2 += 2 * M_PI;
    if (!sweep && theta2 > theta1) theta2 -= 2 * M_PI;
    if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(theta1) || !std::isfinite(theta2) ||
        !std::isfinite(rx) || !std::isfinite(ry))
      throw std::invalid_argument(
          "an elliptical arc to (" + std::to_string(x) + ", " + std::to_string(y) +
          ") has no finite centre (radii or coordinates too large); draw it with smaller values");
    using A2B = svgpp::arc_to_bezier<double>;
    A2B a2b(cx, cy, rx, ry, phi, A2B::circle_angle_tag(), theta1, theta2, A2B::max_angle_tag(), M_PI / 2);
    for (A2B::iterator it(a2b); !it.eof(); it.advance())
      path_cubic_bezier_to(it.p1x(), it.p1y(), it.p2x(), it.p2y(), it.p3x(), it.p3y(), tag::coordinate::absolute());
  }
  void path_close_subpath() {
    if (!subpaths_.empty()) subpaths_.back().closed = true;
  }
  void path_exit() {}

  void on_exit_element() {
    SvgStroke s;
    s.element = element_;
    s.paint = paint_;
    s.r = (rgb_ >> 16) & 0xff;
    s.g = (rgb_ >> 8) & 0xff;
    s.b = rgb_ & 0xff;
    s.opacity = opacity_ * stroke_opacity_;
    for (const auto& sp : subpaths_) s.polylines.push_back(flatten(sp));
    doc_->out->push_back(std::move(s));
  }

 private:
  struct Piece {
    bool cubic;
    Vec2 c1, c2, end;
  };
  struct Subpath {
    Vec2 start;
    std::vector<Piece> pieces;
    bool closed;
  };

  // Where the next drawing command starts (current() without opening a subpath).
  Vec2 current_point() const {
    if (subpaths_.empty()) return Vec2::Zero();
    const Subpath& sp = subpaths_.back();
    return sp.closed || sp.pieces.empty() ? sp.start : sp.pieces.back().end;
  }
  // After a closepath, a drawing command without a moveto starts at the closed subpath's start.
  Subpath& current() {
    if (subpaths_.empty() || subpaths_.back().closed) {
      const Vec2 at = subpaths_.empty() ? Vec2::Zero() : subpaths_.back().start;
      subpaths_.push_back(Subpath{at, {}, false});
    }
    return subpaths_.back();
  }

  // The transform is applied to the control points (a Bezier curve's image under an affine map
  // is the Bezier curve of the images), so the tolerance holds in root user units.
  SvgPolyline flatten(const Subpath& sp) const {
    SvgPolyline pl;
    pl.closed = sp.closed;
    Vec2 p0 = apply(ctm_, sp.start);
    pl.points.push_back(p0);
    pl.curve.push_back(false);
    for (const auto& piece : sp.pieces) {
      const Vec2 p3 = apply(ctm_, piece.end);
      if (piece.cubic) {
        pl.curve.back() = true;  // a curve's ends belong to the curve too (e.g. the joints of an arc's pieces)
        subdivide(p0, apply(ctm_, piece.c1), apply(ctm_, piece.c2), p3, 0, &pl);
      }
      pl.points.push_back(p3);
      pl.curve.push_back(piece.cubic);
      p0 = p3;
    }
    return pl;
  }

  // Appends the inner points of a polyline within the tolerance of the cubic p0..p3 (the curve
  // lies in the hull of its control points, so control points within the tolerance of the chord
  // bound its distance from the chord), splitting at t = 1/2 (de Casteljau).
  void subdivide(const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3, int depth, SvgPolyline* pl) const {
    const Vec2 chord = p3 - p0;
    const double len = chord.norm();
    auto dist = [&](const Vec2& p) {
      const Vec2 d = p - p0;
      return len > 0 ? std::abs(chord.x() * d.y() - chord.y() * d.x()) / len : d.norm();
    };
    if (depth >= 16 || std::max(dist(p1), dist(p2)) <= doc_->tolerance) return;
    const Vec2 p01 = 0.5 * (p0 + p1), p12 = 0.5 * (p1 + p2), p23 = 0.5 * (p2 + p3);
    const Vec2 p012 = 0.5 * (p01 + p12), p123 = 0.5 * (p12 + p23), mid = 0.5 * (p012 + p123);
    subdivide(p0, p01, p012, mid, depth + 1, pl);
    if (++doc_->curve_points > kMaxCurvePoints)
      throw std::invalid_argument("its curves need more than " + std::to_string(kMaxCurvePoints) +
                                  " polyline points within curve_tolerance " + message_number(doc_->tolerance) +
                                  " (the limit for one drawing): give a larger curve_tolerance, or scale the drawing");
    pl->points.push_back(mid);
    pl->curve.push_back(true);
    subdivide(mid, p123, p23, p3, depth + 1, pl);
  }

  SvgElement element_;
  std::vector<Subpath> subpaths_;
};

struct ChildContextFactories {
  template <class ParentContext, class ElementTag, class Enable = void>
  struct apply {
    typedef svgpp::factory::context::on_stack_with_xml_element<BaseContext> type;
  };
};
template <class ElementTag>
struct ChildContextFactories::apply<
    BaseContext, ElementTag,
    typename boost::enable_if<boost::mpl::has_key<svgpp::traits::shape_elements, ElementTag>>::type> {
  typedef svgpp::factory::context::on_stack_with_xml_element<ShapeContext> type;
};

// Unknown SVG elements, attributes and CSS properties (SVG 2, editors' extensions) are skipped,
// as a browser does; malformed values of the attributes read are errors.
struct ErrorPolicy : svgpp::policy::error::raise_exception<BaseContext> {
  template <class XMLElement, class ElementName>
  static bool unknown_element(BaseContext const&, XMLElement const&, ElementName const&) {
    return true;
  }
  template <class XMLAttribute, class AttributeName, class NamespaceId>
  static bool unknown_attribute(BaseContext const&, XMLAttribute const&, AttributeName const&, NamespaceId,
                                tag::source::attribute) {
    return true;
  }
  template <class XMLAttribute, class AttributeName>
  static bool unknown_attribute(BaseContext const&, XMLAttribute const&, AttributeName const&, tag::source::css) {
    return true;
  }
};

typedef boost::mpl::set<tag::element::svg, tag::element::g, tag::element::a, tag::element::switch_, tag::element::path,
                        tag::element::line, tag::element::rect, tag::element::polygon, tag::element::polyline>::type
    processed_elements_t;

typedef boost::mpl::fold<svgpp::traits::shapes_attributes_by_element,
                         boost::mpl::set<tag::attribute::transform, tag::attribute::stroke,
                                         tag::attribute::stroke_opacity, tag::attribute::opacity>::type,
                         boost::mpl::insert<boost::mpl::_1, boost::mpl::_2>>::type processed_attributes_t;

// Absolute coordinates and cubic Beziers only, as SVG++'s `minimal`, but elliptical arcs are
// passed to ShapeContext::path_elliptical_arc_to (SVG's rules for degenerate arcs).
struct ArcsKept : svgpp::policy::path::minimal {
  static const bool arc_as_cubic_bezier = false;
};

typedef svgpp::document_traversal<
    svgpp::processed_elements<processed_elements_t>, svgpp::processed_attributes<processed_attributes_t>,
    svgpp::context_factories<ChildContextFactories>, svgpp::path_policy<ArcsKept>, svgpp::error_policy<ErrorPolicy>>
    document_traversal_t;

const std::set<std::string> kShapes = {"path", "line", "rect", "polygon", "polyline"};
const std::set<std::string> kGroups = {"svg", "g", "a", "switch"};
// Containers of definitions, never drawn themselves (Origami Simulator removes symbol and defs).
const std::set<std::string> kDefinitions = {"defs",    "symbol",         "clipPath",       "mask",   "marker",
                                            "pattern", "linearGradient", "radialGradient", "filter", "metadata"};
const std::set<std::string> kNotRead = {"circle", "ellipse", "text", "use", "image"};

// Numbers every SVG element per tag (document order) and lists what is drawn but not read.
// container: "" inside svg/g/a/switch groups (what SVG++ reads), "#defs" inside definitions
// (never drawn; Origami Simulator removes symbol and defs), else the other element around.
void survey(XmlNode n, const std::string& container, Document& doc, std::map<std::string, int>& count,
            SvgDrawing* out) {
  for (XmlNode c = n->first_node(); c; c = c->next_sibling()) {
    if (c->type() != rapidxml_ns::node_element || !in_svg_namespace(c)) continue;
    const std::string name = local_name(c);
    doc.number[c] = ++count[name];
    if (name == "style") out->has_style_sheet = true;
    if (container == "#defs" || (container.empty() && kDefinitions.count(name))) {
      survey(c, "#defs", doc, count, out);
    } else if (container.empty()) {
      if (kNotRead.count(name))
        out->not_read.push_back(doc.element(c).name() +
                                " is not read: crease lines are path, line, rect, polygon "
                                "and polyline elements (Origami Simulator's rule)" +
                                (name == "use" ? std::string("; a <use> reference is not followed") : std::string()));
      else if (!kShapes.count(name))
        survey(c, kGroups.count(name) ? "" : name, doc, count, out);
    } else {
      if (kShapes.count(name) || kNotRead.count(name))
        out->not_read.push_back(doc.element(c).name() + " inside <" + container +
                                "> is not read (only svg, g, a and switch groups are)");
      survey(c, container, doc, count, out);
    }
  }
}

// Elements may nest at most kMaxDepth levels: the XML parser, SVG++ and survey() each recurse
// once per level, so a deeper file (a few MiB of "<g>") would overflow the stack. Real drawings
// nest a dozen levels. Scans the text the way XML tags go ("<name ...>" opens unless it ends in
// "/>", "</" closes; comments, CDATA, declarations and processing instructions are skipped) and
// returns the offset of the first element nested too deep, or npos; malformed text is left to
// the parser.
constexpr int kMaxDepth = 256;
size_t too_deep(const std::string& t) {
  const size_t npos = std::string::npos, n = t.size();
  int depth = 0;
  for (size_t i = t.find('<'); i != npos; i = t.find('<', i)) {
    const char* skip_to = t.compare(i, 4, "<!--") == 0 ? "-->" : t.compare(i, 9, "<![CDATA[") == 0 ? "]]>" : nullptr;
    if (skip_to || (i + 1 < n && (t[i + 1] == '?' || t[i + 1] == '!'))) {
      const size_t end = t.find(skip_to ? skip_to : ">", i + 2);
      if (end == npos) return npos;
      i = end + 1;
      continue;
    }
    if (i + 1 < n && t[i + 1] == '/') {
      --depth;
      i += 2;
      continue;
    }
    size_t j = i + 1;
    for (char quote = 0; j < n && (quote || t[j] != '>'); ++j)
      if (quote ? t[j] == quote : (t[j] == '"' || t[j] == '\'')) quote = quote ? 0 : t[j];
    if (j >= n) return npos;
    if (t[j - 1] != '/' && ++depth > kMaxDepth) return i;
    i = j + 1;
  }
  return npos;
}

}  // namespace

SvgDrawing read_svg(const std::string& file, const std::string& text, double curve_tolerance) {
  SvgDrawing out;
  Document doc;
  doc.tolerance = curve_tolerance;
  doc.out = &out.strokes;
  doc.line_starts.push_back(0);
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') doc.line_starts.push_back(i + 1);
  if (const size_t at = too_deep(text); at != std::string::npos) {
    const auto lc = line_column(text, at);
    throw std::invalid_argument(file + ": line " + std::to_string(lc.first) + " column " + std::to_string(lc.second) +
                                ": elements nest deeper than " + std::to_string(kMaxDepth) +
                                " levels; a drawing needs a dozen at most (flatten its groups)");
  }
  std::vector<char> buffer(text.begin(), text.end());
  buffer.push_back('\0');
  doc.base = buffer.data();
  rapidxml_ns::xml_document<> xml;
  try {
    xml.parse<0>(buffer.data());
  } catch (const rapidxml_ns::parse_error& e) {
    const auto lc = line_column(text, static_cast<size_t>(e.where<char>() - buffer.data()));
    throw std::invalid_argument(file + ": line " + std::to_string(lc.first) + " column " + std::to_string(lc.second) +
                                ": not valid XML: " + e.what());
  }
  XmlNode root = xml.first_node();
  while (root && root->type() != rapidxml_ns::node_element) root = root->next_sibling();
  if (!root || local_name(root) != "svg")
    throw std::invalid_argument(file + ": the root element is " + (root ? "<" + local_name(root) + ">" : "missing") +
                                ", not <svg>: not an SVG file");
  if (!in_svg_namespace(root))
    throw std::invalid_argument(file +
                                ": the root <svg> element is not in the SVG namespace, so no element is an SVG "
                                "element (browsers and Origami Simulator draw nothing): add xmlns=\"" +
                                std::string(kSvgNamespace) + "\" to it");
  std::map<std::string, int> count;
  doc.number[root] = ++count["svg"];
  survey(root, "", doc, count, &out);
  doc.current = doc.element(root).name();
  try {
    BaseContext context(doc);
    document_traversal_t::load_document(root, context);
  } catch (const std::exception& e) {
    throw std::invalid_argument(file + ": " + doc.current + ": " + e.what());
  }
  return out;
}

}  // namespace oristudio::patterns
