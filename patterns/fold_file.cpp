// fold-file: imports a FOLD file (https://github.com/edemaine/fold, spec 1.1/1.2) as a
// face-based 3D pattern (docs/import.md).
//
// What is read (one frame: the key frame or one of file_frames):
//   vertices_coords   required; [x, y] (z = 0) or [x, y, z], times `scale`
//   faces_vertices    required; counter-clockwise panels, >= 3 distinct vertices each
//   edges_vertices    optional; every entry must be an edge of some face
//   edges_assignment  optional (needs edges_vertices); M, V, F, B, U, C, J
//   edges_foldAngle   optional (needs edges_vertices); degrees, + valley, - mountain, or null
//   faces_edges       optional; checked against faces_vertices and edges_vertices
//   frame_attributes  optional; "abstract" is rejected, "2D" requires z = 0
// Conventions:
//   * node i is vertices_coords[i]; Pattern.dim is always 3 (a 2D file is a flat sheet);
//   * Pattern.edges lists edges_vertices in file order, then the face edges the file does not
//     list ('B' if one face uses them, else 'U'); without edges_vertices, every face edge in
//     order of first appearance ('B' / 'U' the same way);
//   * 'C' (cut) edges between two faces are slits: the plugin duplicates the vertices the slit
//     separates (copies are appended after the file's vertices) and turns the cut into one 'B'
//     edge per face, as the spec asks of mechanical models;
//   * rest_angles = geometry: fold rest angles from the coordinates (EdgeSpec.fold_angle_deg
//     left NaN); fold-angle: EdgeSpec.fold_angle_deg = edges_foldAngle, which triangulate()
//     turns into theta0 = pi - foldAngle (its hinge orientation, core/src/model/triangulate.cpp).
// Every problem is a std::invalid_argument "<file>: <field>[index]...: what is wrong".
#include <oristudio/pattern_plugin.h>

#include "face_sheet.h"
#include "import_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using json = nlohmann::json;
using Vec3 = Eigen::Vector3d;

const char* const kAssignments = "MVFBUCJ";

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// A JSON value for a message, shortened.
std::string show(const json& j) {
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

// "an object", "a string", ... for messages.
std::string a_type(const json& j) {
  const std::string t = j.type_name();
  return (std::string("aeiou").find(t[0]) == std::string::npos ? "a " : "an ") + t;
}

std::string plural(size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A field of the selected frame: its value (null if absent) and its name for messages
// ("faces_vertices" for the key frame, "file_frames[0].faces_vertices" for frame 1).
struct Field {
  const json* value = nullptr;
  std::string name;
  bool present() const { return value != nullptr; }
};

// Where the JSON parser is, as a field path such as "vertices_coords[3][1]", kept up to date by
// the parser's callback, so that an error the parser reports without a position names its field.
// It also refuses nesting deeper than kMaxDepth (a FOLD file nests four levels: file_frames[k].
// faces_vertices[i][j]), which later recursive steps (printing a value) could not handle.
class JsonPath {
 public:
  static constexpr int kMaxDepth = 64;
  explicit JsonPath(std::string file) : file_(std::move(file)) {}
  json::parser_callback_t callback() {
    return [this](int depth, json::parse_event_t event, json& parsed) {
      if (depth > kMaxDepth)
        throw std::invalid_argument(file_ + ": " + str() + ": the JSON nests deeper than " + std::to_string(kMaxDepth) +
                                    " levels; a FOLD file nests at most four");
      switch (event) {
        case json::parse_event_t::object_start:
          stack_.push_back({false, 0, ""});
          break;
        case json::parse_event_t::array_start:
          stack_.push_back({true, 0, ""});
          break;
        case json::parse_event_t::key:
          stack_.back().key = parsed.is_string() ? parsed.get<std::string>() : "";
          break;
        case json::parse_event_t::object_end:
        case json::parse_event_t::array_end:
          if (!stack_.empty()) stack_.pop_back();
          next();
          break;
        case json::parse_event_t::value:
          next();
          break;
      }
      return true;
    };
  }
  std::string str() const {
    std::string s;
    for (size_t k = 0; k < stack_.size(); ++k) {
      if (k == 8 && stack_.size() > 10) {  // a path of dozens of levels: the first and the last
        s += "...";
        k = stack_.size() - 2;
      }
      const Level& l = stack_[k];
      s += l.array ? "[" + std::to_string(l.index) + "]" : (s.empty() ? "" : ".") + l.key;
    }
    return s.empty() ? "the top level" : s;
  }

 private:
  struct Level {
    bool array;
    size_t index;  // arrays: elements completed so far = the index of the current one
    std::string key;
  };
  void next() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
  }
  std::string file_;
  std::vector<Level> stack_;
};

class FoldReader {
 public:
  FoldReader(std::string file, long frame, bool fold_angle_rest, double scale)
      : file_(std::move(file)), frame_(frame), fold_angle_rest_(fold_angle_rest), scale_(scale) {}

  oristudio::Pattern read() {
    load();
    select_frame();
    read_attributes();
    read_vertices();
    read_faces();
    read_edges();
    read_faces_edges();
    check_orientation();
    std::vector<oristudio::patterns::SheetEdge> edges;
    for (const auto& fe : file_edges_) edges.push_back({fe.a, fe.b, fe.assignment, fe.fold_angle_deg});
    return oristudio::patterns::make_sheet(pos_, faces_, edges, fold_angle_rest_);
  }

 private:
  [[noreturn]] void fail(const std::string& msg) const { throw std::invalid_argument(file_ + ": " + msg); }

  // ---- file and frame ------------------------------------------------------------------

  void load() {
    const std::string text = oristudio::patterns::read_import_file(file_);
    JsonPath where(file_);
    try {
      root_ = json::parse(text, where.callback());
    } catch (const json::out_of_range& e) {
      // A number too large for a double (1e999): the parser gives no position, the path does.
      std::string why = e.what();
      const size_t q = why.find('\'');
      const std::string token = q == std::string::npos ? "" : why.substr(q + 1, why.find('\'', q + 1) - q - 1);
      fail(where.str() + ": the number " + token + " is too large for a double (the largest is about 1.8e308)");
    } catch (const json::parse_error& e) {
      // e.byte: 1-based index of the last byte read (where parsing stopped).
      const size_t at = e.byte > 0 ? e.byte - 1 : 0;
      const auto lc = oristudio::patterns::line_column(text, at);
      std::string why = e.what();
      const size_t p = why.find(": ");
      why = p == std::string::npos ? why : why.substr(p + 2);
      fail("not valid JSON at line " + std::to_string(lc.first) + " column " + std::to_string(lc.second) + ": " + why);
    }
    if (!root_.is_object())
      fail("the top level is " + a_type(root_) +
           ", expected an object with FOLD fields (vertices_coords, faces_vertices, ...)");
    if (root_.contains("file_spec") && !root_["file_spec"].is_number())
      fail("file_spec = " + show(root_["file_spec"]) + " is not a number");
  }

  // Builds the chain of dictionaries to look fields up in: the frame itself, then (when it
  // sets frame_inherit: true) its parent frame_parent (default: the key frame), and so on.
  void select_frame() {
    const json* frames = nullptr;
    if (root_.contains("file_frames")) {
      frames = &root_["file_frames"];
      if (!frames->is_array()) fail("file_frames is " + a_type(*frames) + ", expected an array of frames");
      for (size_t k = 0; k < frames->size(); ++k)
        if (!(*frames)[k].is_object())
          fail("file_frames[" + std::to_string(k) + "] is " + a_type((*frames)[k]) + ", expected an object (a frame)");
    }
    const size_t num_frames = frames ? frames->size() : 0;
    long k = frame_ <= 0 ? 0 : frame_;
    if (static_cast<size_t>(k) > num_frames)
      fail("frame = " + std::to_string(frame_) + " but the file has " +
           (frames ? "file_frames with " + plural(num_frames, "entry", "entries") + " (frames 1.." +
                         std::to_string(num_frames) + "; 0 or -1: the key frame)"
                   : std::string("no file_frames (only the key frame: frame = -1 or 0)")));
    std::set<long> seen;
    while (true) {
      seen.insert(k);
      if (k == 0) {
        chain_.push_back({&root_, ""});
        break;
      }
      const json& f = (*frames)[k - 1];
      const std::string prefix = "file_frames[" + std::to_string(k - 1) + "].";
      chain_.push_back({&f, prefix});
      bool inherit = false;
      if (f.contains("frame_inherit")) {
        if (!f["frame_inherit"].is_boolean())
          fail(prefix + "frame_inherit = " + show(f["frame_inherit"]) + " is not a boolean");
        inherit = f["frame_inherit"].get<bool>();
      }
      if (!inherit) {
        incomplete_hint_ =
            " (" + prefix.substr(0, prefix.size() - 1) + " does not set frame_inherit: true, so it must be complete)";
        break;
      }
      long parent = 0;
      if (f.contains("frame_parent")) {
        const json& p = f["frame_parent"];
        if (!p.is_number_integer() || p.get<long>() < 0 || p.get<long>() > static_cast<long>(num_frames))
          fail(prefix + "frame_parent = " + show(p) + " is not a frame id (0 = key frame, 1.." +
               std::to_string(num_frames) + " = file_frames)");
        parent = p.get<long>();
      }
      if (seen.count(parent))
        fail(prefix + "frame_parent = " + std::to_string(parent) + " makes a cycle of inheriting frames");
      k = parent;
    }
  }

  Field field(const std::string& key) const {
    for (const auto& link : chain_)
      if (link.first->contains(key)) return {&(*link.first)[key], link.second + key};
    return {nullptr, chain_.front().second + key};
  }

  // ---- helpers for typed values ----------------------------------------------------------

  const json& array_of(const Field& f) const {
    if (!f.value->is_array()) fail(f.name + " is " + a_type(*f.value) + ", expected an array");
    return *f.value;
  }
  // An integer-valued JSON number (3 or 3.0) as a vertex/edge id, else fails with `what`.
  bool as_index(const json& j, long* out) const {
    if (j.is_number_integer()) {
      *out = j.get<long>();
      return true;
    }
    if (j.is_number_float()) {
      const double d = j.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 1e15) {
        *out = static_cast<long>(d);
        return true;
      }
    }
    return false;
  }
  int vertex_id(const json& j, const std::string& where) const {
    long v = 0;
    if (!as_index(j, &v)) fail(where + " = " + show(j) + " is not a vertex id (expected an integer)");
    if (v < 0 || v >= num_file_vertices_)
      fail(where + " = " + std::to_string(v) + " is not a vertex (" + coords_name_ + " has " +
           plural(num_file_vertices_, "entry", "entries") + ")");
    return static_cast<int>(v);
  }

  // Two field names come from the same frame dictionary (same "file_frames[k]." prefix).
  static bool same_dictionary(const std::string& a, const std::string& b) {
    auto prefix = [](const std::string& s) {
      const size_t dot = s.find('.');
      return dot == std::string::npos ? std::string() : s.substr(0, dot);
    };
    return prefix(a) == prefix(b);
  }

  // ---- frame attributes -------------------------------------------------------------------

  void read_attributes() {
    for (const char* key : {"frame_classes", "frame_attributes"}) {
      const Field f = field(key);
      if (!f.present()) continue;
      const json& a = array_of(f);
      for (size_t k = 0; k < a.size(); ++k)
        if (!a[k].is_string()) fail(f.name + "[" + std::to_string(k) + "] = " + show(a[k]) + " is not a string");
      if (std::string(key) == "frame_attributes")
        for (const auto& s : a) {
          if (s == "abstract")
            fail(f.name + " says \"abstract\": the frame has no coordinates, so it cannot be analysed");
          // Checked against coordinates from the same frame dictionary only (a folded frame
          // may inherit the crease pattern's "2D" while giving 3D coordinates).
          if (s == "2D") attribute_2d_ = f.name;
        }
    }
  }

  // ---- vertices ---------------------------------------------------------------------------

  void read_vertices() {
    const Field f = field("vertices_coords");
    coords_name_ = f.name;
    if (!f.present()) fail(f.name + " is missing: the pattern needs vertex coordinates" + incomplete_hint_);
    const json& a = array_of(f);
    if (a.empty()) fail(f.name + " is empty: the pattern needs vertices");
    num_file_vertices_ = static_cast<int>(a.size());
    pos_.resize(a.size());
    for (size_t v = 0; v < a.size(); ++v) {
      const std::string where = f.name + "[" + std::to_string(v) + "]";
      const json& c = a[v];
      if (!c.is_array()) fail(where + " = " + show(c) + " is not an array of coordinates");
      if (c.size() < 2 || c.size() > 3)
        fail(where + " has " + plural(c.size(), "coordinate", "coordinates") + " (need 2 or 3)");
      Vec3 x = Vec3::Zero();
      for (size_t d = 0; d < c.size(); ++d) {
        if (!c[d].is_number()) fail(where + "[" + std::to_string(d) + "] = " + show(c[d]) + " is not a number");
        x[static_cast<int>(d)] = c[d].get<double>();
        if (!std::isfinite(x[static_cast<int>(d)])) fail(where + "[" + std::to_string(d) + "] is not finite");
      }
      if (!attribute_2d_.empty() && same_dictionary(attribute_2d_, f.name) && x.z() != 0)
        fail(where + " has z = " + fmt(x.z()) + " but " + attribute_2d_ + " says \"2D\"");
      pos_[v] = scale_ * x;
    }
  }

  // ---- faces ------------------------------------------------------------------------------

  void read_faces() {
    const Field f = field("faces_vertices");
    faces_name_ = f.name;
    if (!f.present()) fail(f.name + " is missing: the bar-and-hinge model needs panels (faces)" + incomplete_hint_);
    const json& a = array_of(f);
    if (a.empty()) fail(f.name + " is empty: the bar-and-hinge model needs panels (faces)");
    faces_.resize(a.size());
    for (size_t fi = 0; fi < a.size(); ++fi) {
      const std::string where = f.name + "[" + std::to_string(fi) + "]";
      const json& face = a[fi];
      if (!face.is_array()) fail(where + " = " + show(face) + " is not an array of vertex ids");
      if (face.size() < 3)
        fail(where + " has " + plural(face.size(), "vertex", "vertices") + " (a face needs at least 3)");
      for (size_t k = 0; k < face.size(); ++k)
        faces_[fi].push_back(vertex_id(face[k], where + "[" + std::to_string(k) + "]"));
    }
    oristudio::patterns::FaceNaming naming;
    naming.face = [this](size_t fi) { return faces_name_ + "[" + std::to_string(fi) + "]"; };
    naming.faces = faces_name_;
    naming.vertex = [](int v) { return std::to_string(v); };
    naming.unused = [this](int v) {
      return coords_name_ + "[" + std::to_string(v) + "] (vertex " + std::to_string(v) + ")";
    };
    naming.repeat_hint = " (slit faces with repeated vertices are not supported; use 'C' edges)";
    face_edges_ = oristudio::patterns::check_faces(pos_, faces_, naming, file_ + ": ");
  }

  // ---- edges ------------------------------------------------------------------------------

  void read_edges() {
    const Field ev = field("edges_vertices");
    const Field ea = field("edges_assignment");
    const Field efa = field("edges_foldAngle");
    fold_angle_name_ = efa.name;
    if (!ev.present()) {
      for (const Field* f : {&ea, &efa})
        if (f->present())
          fail(f->name + " is given but " + ev.name + " is missing (it says which vertices each edge joins)");
      if (fold_angle_rest_)
        fail("rest_angles = fold-angle but the frame has no " + efa.name + " (nor " + ev.name + ")");
      return;
    }
    const json& a = array_of(ev);
    edges_name_ = ev.name;
    std::map<std::pair<int, int>, size_t> first;
    for (size_t e = 0; e < a.size(); ++e) {
      const std::string where = ev.name + "[" + std::to_string(e) + "]";
      const json& pair = a[e];
      if (!pair.is_array() || pair.size() != 2)
        fail(where + " = " + show(pair) + " is not a pair [u, v] of vertex ids");
      const int u = vertex_id(pair[0], where + "[0]");
      const int v = vertex_id(pair[1], where + "[1]");
      const std::string shown = where + " = [" + std::to_string(u) + ", " + std::to_string(v) + "]";
      if (u == v) fail(shown + " joins a vertex to itself");
      if (!((pos_[u] - pos_[v]).norm() > 0))
        fail(shown + " has zero length (vertices " + std::to_string(u) + " and " + std::to_string(v) + " coincide)");
      const auto key = std::make_pair(std::min(u, v), std::max(u, v));
      auto ins = first.emplace(key, e);
      if (!ins.second) fail(shown + " repeats " + ev.name + "[" + std::to_string(ins.first->second) + "]");
      if (!face_edges_.uses.count(key)) fail(shown + " is not an edge of any face");
      FileEdge fe;
      fe.a = u;
      fe.b = v;
      fe.faces = face_edges_.uses.at(key).size();
      file_edges_.push_back(fe);
    }
    const size_t ne = file_edges_.size();

    if (ea.present()) {
      const json& s = array_of(ea);
      if (s.size() != ne)
        fail(ea.name + " has " + plural(s.size(), "entry", "entries") + " but " + ev.name + " has " +
             std::to_string(ne));
      for (size_t e = 0; e < ne; ++e) {
        const std::string where = ea.name + "[" + std::to_string(e) + "]";
        const json& c = s[e];
        const std::string letter = c.is_string() ? c.get<std::string>() : std::string();
        if (!c.is_string() || letter.size() != 1 || !std::strchr(kAssignments, letter[0]) || letter[0] == 0) {
          std::string hint;
          if (c.is_string() && letter.size() == 1 &&
              std::strchr(kAssignments, std::toupper(static_cast<unsigned char>(letter[0]))))
            hint = " (FOLD assignments are upper-case)";
          fail(where + " = " + (c.is_string() ? "'" + letter + "'" : show(c)) + " is not one of M, V, F, B, U, C, J" +
               hint);
        }
        file_edges_[e].assignment = letter[0];
        file_edges_[e].assigned = true;
        if (letter[0] == 'B' && file_edges_[e].faces == 2) {
          const auto key = std::make_pair(std::min(file_edges_[e].a, file_edges_[e].b),
                                          std::max(file_edges_[e].a, file_edges_[e].b));
          const auto& uses = face_edges_.uses.at(key);
          fail(where + " = 'B' but edge " + edge_str(e) + " is shared by faces " + std::to_string(uses[0].face) +
               " and " + std::to_string(uses[1].face) +
               " (a border edge has one face; a slit between two faces is 'C')");
        }
      }
    }
    // Without edges_assignment: boundary edges 'B', the others 'U'.
    for (auto& fe : file_edges_)
      if (!fe.assigned) fe.assignment = fe.faces == 1 ? 'B' : 'U';

    if (efa.present()) {
      const json& s = array_of(efa);
      if (s.size() != ne)
        fail(efa.name + " has " + plural(s.size(), "entry", "entries") + " but " + ev.name + " has " +
             std::to_string(ne));
      for (size_t e = 0; e < ne; ++e) {
        const std::string where = efa.name + "[" + std::to_string(e) + "]";
        const json& c = s[e];
        if (c.is_null()) continue;  // unknown: from the geometry
        if (!c.is_number()) fail(where + " = " + show(c) + " is not a number (degrees) or null");
        const double phi = c.get<double>();
        if (!(phi >= -180 && phi <= 180)) fail(where + " = " + fmt(phi) + " is outside [-180, 180] degrees");
        const char asg = file_edges_[e].assignment;
        if (file_edges_[e].assigned && ((asg == 'M' && phi > 0) || (asg == 'V' && phi < 0)))
          fail(where + " = " + fmt(phi) + " is " + (phi > 0 ? "positive (a valley)" : "negative (a mountain)") +
               " but " + ea.name + "[" + std::to_string(e) + "] = '" + std::string(1, asg) +
               "' (FOLD: + valley, - mountain)");
        if (fold_angle_rest_ && file_edges_[e].faces == 2 && asg != 'C' && !(std::abs(phi) < 180))
          fail(where + " = " + fmt(phi) +
               ": rest_angles = fold-angle needs |angle| < 180 on a crease "
               "between two faces (at +-180 the panels lie on each other)");
        file_edges_[e].fold_angle_deg = phi;
      }
    } else if (fold_angle_rest_) {
      fail("rest_angles = fold-angle but the frame has no " + efa.name);
    }
  }

  std::string edge_str(size_t e) const {
    return std::to_string(file_edges_[e].a) + "-" + std::to_string(file_edges_[e].b);
  }

  void read_faces_edges() {
    const Field f = field("faces_edges");
    if (!f.present()) return;
    if (edges_name_.empty()) fail(f.name + " is given but " + field("edges_vertices").name + " is missing");
    const json& a = array_of(f);
    if (a.size() != faces_.size())
      fail(f.name + " has " + plural(a.size(), "entry", "entries") + " but " + faces_name_ + " has " +
           std::to_string(faces_.size()));
    for (size_t fi = 0; fi < a.size(); ++fi) {
      const std::string where = f.name + "[" + std::to_string(fi) + "]";
      const json& row = a[fi];
      const auto& fv = faces_[fi];
      if (!row.is_array() || row.size() != fv.size())
        fail(where + " = " + show(row) + " does not list one edge per side of " + faces_name_ + "[" +
             std::to_string(fi) + "] (" + plural(fv.size(), "side", "sides") + ")");
      for (size_t k = 0; k < fv.size(); ++k) {
        long e = 0;
        if (!as_index(row[k], &e) || e < 0 || e >= static_cast<long>(file_edges_.size()))
          fail(where + "[" + std::to_string(k) + "] = " + show(row[k]) + " is not an edge (" + edges_name_ + " has " +
               plural(file_edges_.size(), "entry", "entries") + ")");
        const int u = fv[k], v = fv[(k + 1) % fv.size()];
        const auto& fe = file_edges_[e];
        if (!((fe.a == u && fe.b == v) || (fe.a == v && fe.b == u)))
          fail(where + "[" + std::to_string(k) + "] = " + std::to_string(e) + " is edge " +
               edge_str(static_cast<size_t>(e)) + ", but side " + std::to_string(k) + " of " + faces_name_ + "[" +
               std::to_string(fi) + "] joins " + std::to_string(u) + "-" + std::to_string(v));
      }
    }
  }

  // rest_angles = fold-angle: the sign of a fold angle is relative to the faces' normals,
  // so both faces of a crease with a fold angle must be oriented alike (counter-clockwise).
  void check_orientation() const {
    if (!fold_angle_rest_) return;
    for (size_t e = 0; e < file_edges_.size(); ++e) {
      const auto& fe = file_edges_[e];
      if (fe.faces != 2 || std::isnan(fe.fold_angle_deg) || fe.assignment == 'C') continue;
      const auto& uses = face_edges_.uses.at({std::min(fe.a, fe.b), std::max(fe.a, fe.b)});
      if (uses[0].forward == uses[1].forward)
        fail(faces_name_ + "[" + std::to_string(uses[0].face) + "] and " + faces_name_ + "[" +
             std::to_string(uses[1].face) + "] run along edge " + edge_str(e) + " (" + edges_name_ + "[" +
             std::to_string(e) +
             "]) in the same direction: with rest_angles = fold-angle the faces "
             "must be oriented consistently (all counter-clockwise), since the sign of " +
             fold_angle_name_ + " is relative to the face normals");
    }
  }

  struct FileEdge {
    int a = 0, b = 0;
    size_t faces = 0;  // faces using the edge (1 or 2)
    char assignment = 'U';
    bool assigned = false;
    double fold_angle_deg = std::numeric_limits<double>::quiet_NaN();
  };

  std::string file_;
  long frame_;
  bool fold_angle_rest_;
  double scale_;

  json root_;
  std::vector<std::pair<const json*, std::string>> chain_;  // frame dictionaries, prefixes
  std::string incomplete_hint_;
  std::string attribute_2d_;
  std::string coords_name_, faces_name_, edges_name_, fold_angle_name_;
  int num_file_vertices_ = 0;
  std::vector<Vec3> pos_;
  std::vector<std::vector<int>> faces_;
  oristudio::patterns::FaceEdges face_edges_;
  std::vector<FileEdge> file_edges_;
};

class FoldFile : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.string("file", std::nullopt,
             "path of the .fold (JSON) file; in a workflow, a relative path is taken relative to "
             "the workflow file")
        .path();
    p.integer("frame", -1L, "frame to import: -1 or 0 = the key frame, k >= 1 = file_frames[k-1]").at_least(-1);
    p.string("rest_angles", std::string("geometry"),
             "fold rest angles: 'geometry' = from the coordinates, 'fold-angle' = pi - edges_foldAngle "
             "(a null entry: from the coordinates)")
        .choices({"geometry", "fold-angle"});
    p.real("scale", 1.0, "multiplies every coordinate").greater_than(0);
    return p;
  }

  explicit FoldFile(const oristudio::ParamSet& p) {
    if (p.string("file").empty())
      throw std::invalid_argument("fold-file: file is empty: give the path of a .fold file");
    const std::string& mode = p.string("rest_angles");
    if (mode != "geometry" && mode != "fold-angle")
      throw std::invalid_argument("fold-file: rest_angles = '" + mode + "' is not one of: geometry, fold-angle");
    const double scale = p.real("scale");
    if (!(scale > 0)) throw std::invalid_argument("fold-file: scale must be > 0, got " + fmt(scale));
    // Read once: every problem of the file is reported when the pattern is set up.
    pattern_ = FoldReader(p.string("file"), p.integer("frame"), mode == "fold-angle", scale).read();
  }

  oristudio::Pattern generate() const override { return pattern_; }

 private:
  oristudio::Pattern pattern_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(FoldFile, "fold-file",
                           "A FOLD file (vertices_coords, faces_vertices, edges_vertices/assignment/foldAngle, "
                           "file_frames) as a bar-and-hinge sheet; node sets all, boundary, interior, corners.");
