// obj-file: a Wavefront OBJ mesh (MERLIN2's freeform input) as a face-based 3D sheet
// (docs/import.md). Debian's tinyobjloader (double precision) reads the file.
//
//   v x y z        node i-1 for the i-th v line, times `scale`
//   f a b c ...    a panel (polygon, any size; a/t/n forms accepted, texture and normal ignored),
//                  counter-clockwise about the outward normal as OBJ's convention has it
//   l a b c ...    inside a group or object named as an assignment (g mountain, o V, ...): the
//                  polyline's edges get that assignment (docs/import.md lists the names)
// Edges of two faces are creases ('U': fold hinges resting as the geometry is, MERLIN2's reading),
// edges of one face the boundary ('B'), unless a line group or the `assignments` file says
// otherwise. Every problem is a std::invalid_argument naming the file, line and element.
#include <oristudio/pattern_plugin.h>

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "face_sheet.h"
#include "import_file.h"

namespace {

using Vec3 = Eigen::Vector3d;
using Key = std::pair<int, int>;

Key key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Assignment names a line group (g / o) may have.
char assignment_named(const std::string& name) {
  static const std::map<std::string, char> kNames = {
      {"m", 'M'},        {"mountain", 'M'}, {"v", 'V'},        {"valley", 'V'}, {"f", 'F'},   {"facet", 'F'},
      {"flat", 'F'},     {"b", 'B'},        {"boundary", 'B'}, {"border", 'B'}, {"u", 'U'},   {"unassigned", 'U'},
      {"undriven", 'U'}, {"c", 'C'},        {"cut", 'C'},      {"j", 'J'},      {"join", 'J'}};
  auto it = kNames.find(lower(name));
  return it == kNames.end() ? 0 : it->second;
}

// 1-based line numbers of the lines of `text` that start with `tag` and a blank (v, f, l).
std::vector<size_t> lines_of(const std::string& text, const std::string& tag) {
  std::vector<size_t> out;
  std::istringstream in(text);
  std::string line;
  for (size_t n = 1; std::getline(in, line); ++n) {
    const size_t p = line.find_first_not_of(" \t");
    if (p != std::string::npos && line.compare(p, tag.size(), tag) == 0 && p + tag.size() < line.size() &&
        std::isspace(static_cast<unsigned char>(line[p + tag.size()])))
      out.push_back(n);
  }
  return out;
}

class ObjReader {
 public:
  ObjReader(std::string file, std::string assignments, double scale)
      : file_(std::move(file)), assignments_file_(std::move(assignments)), scale_(scale) {}

  oristudio::Pattern read() {
    const std::string text = oristudio::patterns::read_import_file(file_);
    face_lines_ = lines_of(text, "f");
    vertex_lines_ = lines_of(text, "v");
    load(text);
    oristudio::patterns::FaceNaming naming;
    naming.face = [this](size_t f) { return face_name(f); };
    naming.faces = "the faces";
    naming.vertex = [](int v) { return std::to_string(v + 1); };
    naming.unused = [this](int v) { return vertex_name(v); };
    const auto fe = oristudio::patterns::check_faces(pos_, faces_, naming, file_ + ": ");
    read_line_groups(text, fe);
    if (!assignments_file_.empty()) read_assignments(fe);
    std::vector<oristudio::patterns::SheetEdge> edges;
    for (const auto& [k, a] : assigned_) edges.push_back({k.first, k.second, a.assignment});
    oristudio::Pattern p = oristudio::patterns::make_sheet(pos_, faces_, edges, false);
    report(&p);
    return p;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw std::invalid_argument(file_ + ": " + why); }
  std::string face_name(size_t f) const {
    return "face " + std::to_string(f + 1) +
           (face_lines_.size() == faces_.size() ? " (line " + std::to_string(face_lines_[f]) + ")" : "");
  }
  std::string vertex_name(int v) const {
    return "vertex " + std::to_string(v + 1) +
           (vertex_lines_.size() == pos_.size() ? " (line " + std::to_string(vertex_lines_[v]) + ")" : "");
  }

  // tinyobjloader reads face ids with atoi, which wraps (f 4294967297 ... would be vertex 1):
  // every id of an f line is checked here first, as a 64-bit integer, against the vertices.
  void check_face_ids(const std::string& text) const {
    std::istringstream in(text);
    std::string line;
    const long total = static_cast<long>(vertex_lines_.size());
    long so_far = 0, faces = 0;
    for (size_t n = 1; std::getline(in, line); ++n) {
      std::istringstream ls(line);
      std::string tag;
      if (!(ls >> tag)) continue;
      if (tag == "v") ++so_far;
      if (tag != "f") continue;
      const std::string face = "face " + std::to_string(++faces) + " (line " + std::to_string(n) + ")";
      for (std::string tok; ls >> tok;) {
        const std::string id = tok.substr(0, tok.find('/'));
        errno = 0;
        char* end = nullptr;
        const long long v = std::strtoll(id.c_str(), &end, 10);
        if (id.empty() || *end != '\0' || errno == ERANGE)
          fail(face + ": '" + tok + "' is not a vertex id (an integer, from 1; negative: counted back)");
        if (v == 0 || v > total)
          fail(face + " uses vertex " + id + ", but the file has " + std::to_string(total) + " vertices");
        if (v < -so_far)
          fail(face + " uses vertex " + id + ", but only " + std::to_string(so_far) + " vertices come before it");
      }
    }
  }

  void load(const std::string& text) {
    check_face_ids(text);
    std::istringstream in(text);
    std::string warn, err;
    // No material reader: an mtllib is not opened (materials mean nothing to the model).
    const bool ok = tinyobj::LoadObj(&attrib_, &shapes_, &materials_, &warn, &err, &in, nullptr, false);
    for (std::istringstream w(warn); std::getline(w, warn);)
      if (!warn.empty() && warn.find("mtl") == std::string::npos) warnings_.push_back(file_ + ": " + warn);
    if (!ok || !err.empty()) fail("not a valid OBJ file: " + (err.empty() ? std::string("tinyobjloader failed") : err));
    const size_t nv = attrib_.vertices.size() / 3;
    if (nv == 0) fail("no vertex (v line): the pattern needs vertices");
    for (size_t v = 0; v < nv; ++v) {
      const Vec3 x(attrib_.vertices[3 * v], attrib_.vertices[3 * v + 1], attrib_.vertices[3 * v + 2]);
      if (!x.allFinite()) fail(vertex_name(static_cast<int>(v)) + " has a coordinate that is not a finite number");
      pos_.push_back(scale_ * x);
    }
    for (const auto& s : shapes_) {
      size_t at = 0;
      for (const int n : s.mesh.num_face_vertices) {
        std::vector<int> face;
        for (int k = 0; k < n; ++k) face.push_back(s.mesh.indices[at + k].vertex_index);
        at += n;
        const size_t f = faces_.size();
        faces_.push_back(face);
        if (face.size() < 3)
          fail(face_name(f) + " has " + std::to_string(face.size()) + " vertices (a face needs at least 3)");
        for (int v : face)
          if (v < 0 || v >= static_cast<int>(nv))
            fail(face_name(f) + " uses vertex " + std::to_string(v + 1) + ", but the file has " + std::to_string(nv) +
                 " vertices");
      }
    }
    if (faces_.empty()) fail("no face (f line): the bar-and-hinge model needs panels");
  }

  // Edge (a, b) gets an assignment from `from` (origin 0: a line group, 1: the assignments file,
  // which overrides the groups); 'B' only on the border; no edge twice with two assignments from
  // the same origin.
  // a and b are 0-based ids as read (64-bit, so a huge id is refused rather than wrapped).
  void assign(const oristudio::patterns::FaceEdges& fe, long la, long lb, char asg, const std::string& from,
              int origin) {
    const long nv = static_cast<long>(pos_.size());
    if (la < 0 || la >= nv || lb < 0 || lb >= nv)
      fail(from + ": vertex " + std::to_string((la < 0 || la >= nv ? la : lb) + 1) + " does not exist (the file has " +
           std::to_string(nv) + " vertices)");
    const int a = static_cast<int>(la), b = static_cast<int>(lb);
    auto it = fe.uses.find(key(a, b));
    if (a == b || it == fe.uses.end())
      fail(from + ": " + std::to_string(a + 1) + "-" + std::to_string(b + 1) + " is not an edge of any face");
    if (asg == 'B' && it->second.size() == 2)
      fail(from + ": edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1) + " is 'B' but is shared by " +
           face_name(it->second[0].face) + " and " + face_name(it->second[1].face) + " (a boundary edge has one face)");
    auto ins = assigned_.emplace(key(a, b), Assigned{asg, from, origin});
    Assigned& was = ins.first->second;
    if (!ins.second && was.origin == origin && was.assignment != asg)
      fail(from + ": edge " + std::to_string(a + 1) + "-" + std::to_string(b + 1) + " is '" + std::string(1, asg) +
           "' but " + was.from + " made it '" + std::string(1, was.assignment) + "'");
    was = Assigned{asg, from, origin};
  }

  // Line groups are read from the text here: tinyobjloader 2.0rc10 keeps the `l` lines of only
  // the last of several groups that have no faces. An `l` line is "l v1 v2 ..." (each v or v/vt,
  // from 1, or negative: relative to the vertices so far), in the group or object named last.
  void read_line_groups(const std::string& text, const oristudio::patterns::FaceEdges& fe) {
    std::istringstream in(text);
    std::string line, group;
    long vertices = 0;
    std::set<std::string> ignored;
    for (size_t n = 1; std::getline(in, line); ++n) {
      std::istringstream ls(line);
      std::string tag;
      if (!(ls >> tag)) continue;
      if (tag == "v") ++vertices;
      if (tag == "g" || tag == "o") {
        group.clear();
        std::getline(ls >> std::ws, group);
        while (!group.empty() && std::isspace(static_cast<unsigned char>(group.back()))) group.pop_back();
      }
      if (tag != "l") continue;
      const char asg = assignment_named(group);
      if (!asg) {
        if (ignored.insert(group).second)
          warnings_.push_back(file_ + ":" + std::to_string(n) + ": the lines (l) of group '" + group +
                              "' are ignored: a line group named mountain, valley, facet, boundary, unassigned, cut "
                              "or join (or M, V, F, B, U, C, J) assigns its edges");
        continue;
      }
      std::vector<long> ids;
      for (std::string tok; ls >> tok;) {
        long v = 0;
        try {
          v = std::stol(tok.substr(0, tok.find('/')));
        } catch (const std::exception&) {
          fail("line " + std::to_string(n) + ": '" + tok + "' is not a vertex id");
        }
        ids.push_back(v < 0 ? vertices + v : v - 1);
      }
      const std::string from = "line " + std::to_string(n) + " (group '" + group + "')";
      for (size_t k = 0; k + 1 < ids.size(); ++k) assign(fe, ids[k], ids[k + 1], asg, from, 0);
    }
  }

  // The companion file: one edge per line, "i j A" (OBJ vertex ids, from 1; A one of
  // M V F B U C J); '#' starts a comment.
  void read_assignments(const oristudio::patterns::FaceEdges& fe) {
    const std::string text = oristudio::patterns::read_import_file(assignments_file_);
    std::istringstream in(text);
    std::string line;
    for (size_t n = 1; std::getline(in, line); ++n) {
      const std::string where = assignments_file_ + ":" + std::to_string(n);
      line = line.substr(0, line.find('#'));
      std::istringstream ls(line);
      long a = 0, b = 0;
      std::string asg, extra;
      if (!(ls >> a)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        throw std::invalid_argument(where + ": expected \"i j A\" (two vertex ids and an assignment), got \"" + line +
                                    "\"");
      }
      if (!(ls >> b >> asg) || (ls >> extra) || asg.size() != 1 ||
          std::string("MVFBUCJ").find(asg[0]) == std::string::npos)
        throw std::invalid_argument(where + ": expected \"i j A\" with A one of M, V, F, B, U, C, J, got \"" + line +
                                    "\"");
      assign(fe, a - 1, b - 1, asg[0], where, 1);
    }
  }

  void report(oristudio::Pattern* p) const {
    std::map<char, int> by;
    for (const auto& e : p->edges) by[e.assignment]++;
    auto& r = p->report;
    r.figures = {{"vertices", static_cast<double>(pos_.size())}, {"faces", static_cast<double>(faces_.size())}};
    for (char a : std::string("BMVFUCJ"))
      if (by[a] || a == 'B' || a == 'U') r.figures.push_back({std::string("edges.") + a, by[a]});
    r.figures.push_back({"assigned_edges", static_cast<double>(assigned_.size())});
    r.warnings = warnings_;
  }

  std::string file_, assignments_file_;
  double scale_;
  tinyobj::attrib_t attrib_;
  std::vector<tinyobj::shape_t> shapes_;
  std::vector<tinyobj::material_t> materials_;
  std::vector<size_t> face_lines_, vertex_lines_;
  std::vector<Vec3> pos_;
  std::vector<std::vector<int>> faces_;
  struct Assigned {
    char assignment;
    std::string from;
    int origin;
  };
  std::map<Key, Assigned> assigned_;
  std::vector<std::string> warnings_;
};

class ObjFile : public oristudio::PatternGenerator {
 public:
  static oristudio::ParamSpecList Params() {
    oristudio::ParamSpecList p;
    p.string("file", std::nullopt,
             "path of the .obj file (v and f lines; MERLIN2's freeform input); in a workflow, a relative path is "
             "taken relative to the workflow file")
        .path();
    p.string("assignments", std::string(""),
             "optional companion file: one edge per line, \"i j A\" (OBJ vertex ids from 1, A one of M V F B U C J); "
             "relative to the workflow file")
        .path();
    p.real("scale", 1.0, "multiplies every coordinate").greater_than(0);
    return p;
  }

  explicit ObjFile(const oristudio::ParamSet& p) {
    if (p.string("file").empty()) throw std::invalid_argument("obj-file: file is empty: give the path of an .obj file");
    pattern_ = ObjReader(p.string("file"), p.string("assignments"), p.real("scale")).read();
  }

  oristudio::Pattern generate() const override { return pattern_; }

 private:
  oristudio::Pattern pattern_;
};

}  // namespace

ORISTUDIO_REGISTER_PATTERN(ObjFile, "obj-file",
                           "A Wavefront OBJ mesh (v, f; optional edge assignments) as a bar-and-hinge sheet: interior "
                           "edges are creases, the others boundary; node sets all, boundary, interior, corners.");
