// Exports: sheet meshes (OBJ, binary STL, thick solids) and FOLD documents (export_mesh.h).
#include "outputs/export_mesh.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

#include "model/elements.h"
#include <oristudio/version.h>

namespace oristudio::studio {

namespace {

using Key = std::pair<int, int>;
Key key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

Eigen::Vector3d row3(const Eigen::MatrixXd& X, int i) { return X.row(i).transpose(); }

// Per vertex, the offset d of the upper surface for a unit half-thickness: d . n_f = 1 for the
// unit normal n_f of every triangle at the vertex, in the least-squares sense (area-weighted,
// minimum norm), so that each panel's slab keeps its thickness where panels meet at a crease
// (the bisector scaled by 1/cos(fold/2) for two panels; the normal on a flat region). |d| is
// capped at 2 (folds beyond 120 degrees get thinner there instead of spiking).
Eigen::MatrixXd offset_directions(const std::vector<std::array<int, 3>>& F, const Eigen::MatrixXd& X) {
  std::vector<Eigen::Matrix3d> M(X.rows(), Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector3d> b(X.rows(), Eigen::Vector3d::Zero());
  for (const auto& t : F) {
    const Eigen::Vector3d c = (row3(X, t[1]) - row3(X, t[0])).cross(row3(X, t[2]) - row3(X, t[0]));
    const double w = c.norm();  // 2 area
    if (!(w > 0)) continue;
    const Eigen::Vector3d n = c / w;
    for (int v : t) {
      M[v] += w * n * n.transpose();
      b[v] += w * n;
    }
  }
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(X.rows(), 3);
  for (int i = 0; i < D.rows(); ++i) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M[i]);
    const Eigen::Vector3d lam = es.eigenvalues();
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
      if (lam[k] > 1e-9 * lam[2]) d += es.eigenvectors().col(k) * (es.eigenvectors().col(k).dot(b[i]) / lam[k]);
    if (d.norm() > 2) d *= 2 / d.norm();
    D.row(i) = d.transpose();
  }
  return D;
}

void put_u32(std::string& s, uint32_t v) {
  for (int b = 0; b < 4; ++b) s.push_back(static_cast<char>((v >> (8 * b)) & 0xff));
}
void put_f32(std::string& s, double d) {
  const float f = static_cast<float>(d);
  uint32_t v;
  std::memcpy(&v, &f, 4);
  put_u32(s, v);  // little-endian whatever the host's order
}

}  // namespace

std::optional<SheetSurface> sheet_surface(const SceneInstance& scene, PanelScheme scheme, std::string* why) {
  if (scene.pattern.faces.empty() || scene.model.dim != 3) {
    *why = "the pattern has no panels (faces), so there is no sheet to export";
    return std::nullopt;
  }
  SheetSurface s;
  s.triangulation = triangulate(scene.pattern, scheme);
  s.num_nodes = scene.model.num_nodes();
  if (s.triangulation.nodes.rows() != s.num_nodes) {
    *why = "the model has " + std::to_string(s.num_nodes) + " nodes but its panels' triangulation " +
           std::to_string(s.triangulation.nodes.rows()) + ", so the panels cannot be placed";
    return std::nullopt;
  }
  return s;
}

Eigen::MatrixXd deformed_nodes(const Model& m, const PathState& s) {
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(m.num_nodes(), 3);
  for (int i = 0; i < m.num_nodes(); ++i)
    for (int c = 0; c < m.dim; ++c) X(i, c) = m.X0[i * m.dim + c] + s.u[i * m.dim + c];
  return X;
}

TriangleMesh sheet_mesh(const SheetSurface& sheet, const Eigen::MatrixXd& X, double thickness) {
  const auto& tris = sheet.triangulation.triangles;
  const auto& face_of = sheet.triangulation.triangle_face;
  TriangleMesh m;
  int num_faces = 0;
  for (int f : face_of) num_faces = std::max(num_faces, f + 1);
  for (int f = 0; f < num_faces; ++f) m.group_names.push_back("panel_" + std::to_string(f));
  const int n = static_cast<int>(X.rows());
  if (!(thickness > 0)) {
    m.V = X;
    m.F = tris;
    m.group = face_of;
    return m;
  }
  // Top (+t/2, vertices 0..n-1) and bottom (-t/2, vertices n..2n-1, triangles reversed).
  const Eigen::MatrixXd N = offset_directions(tris, X);
  m.V.resize(2 * n, 3);
  m.V.topRows(n) = X + 0.5 * thickness * N;
  m.V.bottomRows(n) = X - 0.5 * thickness * N;
  for (size_t t = 0; t < tris.size(); ++t) {
    const auto& a = tris[t];
    m.F.push_back(a);
    m.group.push_back(face_of[t]);
    m.F.push_back({a[0] + n, a[2] + n, a[1] + n});
    m.group.push_back(face_of[t]);
  }
  // Boundary edges: used by one triangle; the wall runs against the top's direction a->b.
  std::map<Key, int> uses;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) ++uses[key(t[k], t[(k + 1) % 3])];
  m.group_names.push_back("side");
  const int side = static_cast<int>(m.group_names.size()) - 1;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (uses[key(a, b)] != 1) continue;
      m.F.push_back({b, a, a + n});
      m.F.push_back({b, a + n, b + n});
      m.group.push_back(side);
      m.group.push_back(side);
    }
  return m;
}

std::string obj_text(const TriangleMesh& mesh, const std::string& header) {
  std::ostringstream o;
  o.precision(17);
  std::istringstream h(header);
  for (std::string line; std::getline(h, line);) o << "# " << line << "\n";
  for (int i = 0; i < mesh.V.rows(); ++i)
    o << "v " << mesh.V(i, 0) << " " << mesh.V(i, 1) << " " << mesh.V(i, 2) << "\n";
  // Triangles grouped: one `g` per group, in group order.
  std::vector<std::vector<size_t>> by_group(mesh.group_names.size());
  for (size_t t = 0; t < mesh.F.size(); ++t) by_group[mesh.group[t]].push_back(t);
  for (size_t g = 0; g < by_group.size(); ++g) {
    if (by_group[g].empty()) continue;
    o << "g " << mesh.group_names[g] << "\n";
    for (size_t t : by_group[g])
      o << "f " << mesh.F[t][0] + 1 << " " << mesh.F[t][1] + 1 << " " << mesh.F[t][2] + 1 << "\n";
  }
  return o.str();
}

std::string stl_binary(const TriangleMesh& mesh, const std::string& header) {
  std::string s = header.substr(0, 80);
  // A binary STL header must not start with "solid" (readers would take it for ASCII STL).
  if (s.rfind("solid", 0) == 0) s[0] = 'S';
  s.resize(80, ' ');
  put_u32(s, static_cast<uint32_t>(mesh.F.size()));
  for (const auto& t : mesh.F) {
    Eigen::Vector3d nrm = (row3(mesh.V, t[1]) - row3(mesh.V, t[0])).cross(row3(mesh.V, t[2]) - row3(mesh.V, t[0]));
    if (nrm.norm() > 0) nrm.normalize();
    for (int c = 0; c < 3; ++c) put_f32(s, nrm[c]);
    for (int v : t)
      for (int c = 0; c < 3; ++c) put_f32(s, mesh.V(v, c));
    s.append(2, '\0');
  }
  return s;
}

std::vector<EdgeSpec> fold_edges(const Pattern& pattern) {
  std::map<Key, int> faces_at;
  std::vector<Key> order;  // face edges in order of first appearance
  for (const auto& f : pattern.faces)
    for (size_t v = 0; v < f.size(); ++v) {
      const Key k = key(f[v], f[(v + 1) % f.size()]);
      if (faces_at[k]++ == 0) order.push_back(k);
    }
  std::vector<EdgeSpec> edges;
  std::map<Key, bool> listed;
  for (const auto& e : pattern.edges) {
    const Key k = key(e.a, e.b);
    if (!faces_at.count(k) || listed[k]) continue;  // not a face edge: fold-file would refuse it
    listed[k] = true;
    edges.push_back(e);
  }
  for (const Key& k : order)
    if (!listed[k]) edges.push_back({k.first, k.second, faces_at[k] == 1 ? 'B' : 'U'});
  return edges;
}

std::vector<double> fold_angles_deg(const SheetSurface& sheet, const std::vector<EdgeSpec>& edges,
                                    const Eigen::MatrixXd& X) {
  std::map<Key, const HingeSpec*> hinge_at;
  for (const auto& h : sheet.triangulation.hinges) hinge_at[key(h.j, h.k)] = &h;
  std::vector<double> angles;
  for (const auto& e : edges) {
    const auto it = hinge_at.find(key(e.a, e.b));
    if (it == hinge_at.end()) {
      angles.push_back(0);
      continue;
    }
    const HingeSpec& h = *it->second;
    const double theta = dihedral_angle(row3(X, h.j), row3(X, h.k), row3(X, h.i), row3(X, h.l), nullptr, nullptr);
    const double rho = 180 - theta * 180 / M_PI;  // theta in [0, 2pi): (-180, 180]
    // Round-off of a flat hinge is flat (its sign would contradict a mountain or valley).
    angles.push_back(std::abs(rho) < 1e-9 ? 0.0 : rho);
  }
  return angles;
}

namespace {

nlohmann::json coords_json(const Eigen::MatrixXd& X, int rows) {
  nlohmann::json c = nlohmann::json::array();
  for (int i = 0; i < rows; ++i) c.push_back({X(i, 0), X(i, 1), X(i, 2)});
  return c;
}

bool flat(const Eigen::MatrixXd& X, int rows) {
  for (int i = 0; i < rows; ++i)
    if (X(i, 2) != 0) return false;
  return true;
}

// The assignments with each mountain or valley crease that folds the other way (a pop-through)
// given its actual direction: FOLD asks the sign of the angle to match the assignment.
nlohmann::json agreeing_assignment(const std::vector<EdgeSpec>& edges, const std::vector<double>& angles) {
  nlohmann::json a = nlohmann::json::array();
  for (size_t e = 0; e < edges.size(); ++e) {
    char c = edges[e].assignment;
    if ((c == 'M' && angles[e] > 0) || (c == 'V' && angles[e] < 0)) c = c == 'M' ? 'V' : 'M';
    a.push_back(std::string(1, c));
  }
  return a;
}

}  // namespace

nlohmann::json fold_document(const SceneInstance& scene, const SheetSurface& sheet, const std::string& title,
                             const std::vector<FoldFrame>& frames) {
  using json = nlohmann::json;
  const Pattern& p = scene.pattern;
  const int nv = p.num_nodes();  // N5B8 centres are the model's, not the pattern's
  PathState undeformed;
  undeformed.u = Eigen::VectorXd::Zero(scene.model.num_dofs());
  const Eigen::MatrixXd X0 = deformed_nodes(scene.model, undeformed);
  const std::vector<EdgeSpec> edges = fold_edges(p);
  json d;
  d["file_spec"] = 1.2;
  d["file_creator"] = std::string("OriStudio ") + ORISTUDIO_VERSION_STRING;
  d["file_title"] = title;
  d["file_classes"] = frames.empty() ? json{"singleModel"} : json{"singleModel", "animation"};
  d["frame_title"] = "crease pattern";
  d["frame_classes"] = {"creasePattern"};
  d["frame_attributes"] = {flat(X0, nv) ? "2D" : "3D", "manifold"};
  d["vertices_coords"] = coords_json(X0, nv);
  json ev = json::array();
  for (const auto& e : edges) ev.push_back({e.a, e.b});
  d["edges_vertices"] = ev;
  const std::vector<double> angles0 = fold_angles_deg(sheet, edges, X0);
  const json asg0 = agreeing_assignment(edges, angles0);
  d["edges_assignment"] = asg0;
  d["edges_foldAngle"] = angles0;
  d["faces_vertices"] = p.faces;
  json ff = json::array();
  for (const FoldFrame& f : frames) {
    json fr = f.extra.is_object() ? f.extra : json::object();
    fr["frame_title"] = f.title;
    fr["frame_classes"] = {"foldedForm"};
    fr["frame_attributes"] = {flat(f.X, nv) ? "2D" : "3D", "manifold"};
    fr["frame_parent"] = 0;
    fr["frame_inherit"] = true;
    fr["vertices_coords"] = coords_json(f.X, nv);
    const std::vector<double> angles = fold_angles_deg(sheet, edges, f.X);
    fr["edges_foldAngle"] = angles;
    const json asg = agreeing_assignment(edges, angles);
    if (asg != asg0) fr["edges_assignment"] = asg;
    ff.push_back(fr);
  }
  if (!frames.empty()) d["file_frames"] = ff;
  return d;
}

nlohmann::json fold_simulator_document(const SceneInstance& scene, const SheetSurface& sheet, const std::string& title,
                                       const FoldFrame& target) {
  nlohmann::json d = fold_document(scene, sheet, title, {});
  const std::vector<EdgeSpec> edges = fold_edges(scene.pattern);
  const std::vector<double> angles = fold_angles_deg(sheet, edges, target.X);
  d["frame_title"] = "crease pattern, fold angles of " + target.title;
  d["edges_assignment"] = agreeing_assignment(edges, angles);
  d["edges_foldAngle"] = angles;
  nlohmann::json t = target.extra.is_object() ? target.extra : nlohmann::json::object();
  t["frame_title"] = target.title;
  d["oristudio:target"] = t;
  return d;
}

}  // namespace oristudio::studio
