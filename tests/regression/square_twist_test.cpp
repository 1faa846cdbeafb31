// The bistable square twist (workflows/square-twist-bistable.yaml; Silverberg et al., Nature
// Materials 14, 389 (2015); docs/patterns.md "Square twist"): pre-creased (rest fold 90 degrees),
// panels bending 100 times more stiffly than the creases fold, starting flat-folded, one corner
// drawn out along the diagonal to the flat sheet's, the central square free to turn. Asserted:
//  * the studio's verdict: bistable, the second stable state at the end of the path;
//  * two stable states, each found by releasing the corners (supports only) and checking the
//    tangent's lowest eigenvalue: the folded one (every crease within 4 degrees of 180, in
//    its assigned sense, corners at half the flat sheet's distance) and the unfolded one
//    (every crease within 12 degrees of flat, the valleys in their sense, the square turned
//    back by 180 - 2 * twist = 120 degrees against the corners);
//  * the barrier between them along the path: a state of bending energy (over half of its
//    energy) at least 4 times either well's energy;
//  * what it depends on: the folded state is stable only above a critical K_bend / K_fold,
//    which grows with the twist angle.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "model/elements.h"
#include "path/solver.h"
#include "design/stages.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

struct Twist {
  PluginLoader loader;
  Workflow w;
  SceneInstance sc;
  explicit Twist(const std::vector<std::string>& sets = {}) {
    w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/square-twist-bistable.yaml", sets, loader);
    sc = SceneBuilder(loader, w.scene).build({}, {});
  }
};

// A state of the sheet, measured (node ids of patterns/square_twist.cpp: C_k = k, S_k = 12 + k).
struct State {
  bool converged = true;
  Eigen::VectorXd u;
  EnergySplit energy;
  double min_eigenvalue = 0;
  double max_fold_deg = 0;     // the most folded crease, degrees (0 flat, 180 folded onto itself)
  double min_fold_deg = 180;   // the least folded one
  int reversed = 0;            // creases folded against their assignment (their rest fold's sense)
  int reversed_valleys = 0;    // ... of them valleys
  double corner_distance = 0;  // |S2 - S0| in the plane
  double square_angle = 0;     // direction of C0 -> C2 against S0 -> S2, degrees
};

State measure(const SceneInstance& sc, const Eigen::VectorXd& u) {
  State r;
  r.u = u;
  r.energy = sc.model.energy(u);
  const Eigen::VectorXd x = sc.model.X0 + u;
  auto node = [&](int i) { return Eigen::Vector3d(x.segment<3>(3 * i)); };
  for (const auto& h : sc.model.hinges) {
    if (sc.model.families[h.family].bucket != "fold") continue;
    const double t = dihedral_angle(node(h.n[0]), node(h.n[1]), node(h.n[2]), node(h.n[3]), nullptr, nullptr);
    const double fold = std::abs(t - M_PI) * 180 / M_PI;
    r.max_fold_deg = std::max(r.max_fold_deg, fold);
    r.min_fold_deg = std::min(r.min_fold_deg, fold);
    const bool against = (t - M_PI) * (h.theta0 - M_PI) < 0;
    r.reversed += against;
    r.reversed_valleys += against && h.theta0 < M_PI;
  }
  const Eigen::Vector3d s = node(14) - node(12), c = node(2) - node(0);
  r.corner_distance = s.head<2>().norm();
  r.square_angle = (std::atan2(c.y(), c.x()) - std::atan2(s.y(), s.x())) * 180 / M_PI;
  return r;
}

// The equilibrium reached from `u0` with the corners released (the supports alone hold the
// sheet), and its lowest free-dof eigenvalue.
State release(const SceneInstance& sc, const Eigen::VectorXd& u0) {
  BoundaryConditions bc = sc.bc;
  bc.prescribed.clear();
  const auto free = bc.free_dofs(sc.model.num_dofs());
  Eigen::VectorXd u = u0;
  NewtonOptions no;
  no.max_iterations = 200;
  no.residual_tolerance = 1e-10;
  const bool ok = solve_equilibrium(sc.model, bc, free, u, no).ok();
  State r = measure(sc, u);
  r.converged = ok;
  if (ok) {
    Eigen::VectorXd vals;
    lowest_eigenpairs(sc.model, free, u, 1, &vals, nullptr);
    r.min_eigenvalue = vals[0];
  }
  return r;
}

std::string describe(const State& s) {
  std::ostringstream o;
  o << "E " << s.energy.total() << " (bars " << s.energy.bar << ", folds " << s.energy.fold << ", bending "
    << s.energy.bend << "), lowest eigenvalue " << s.min_eigenvalue << ", folds " << s.min_fold_deg << " .. "
    << s.max_fold_deg << " deg, " << s.reversed << " reversed, corners " << s.corner_distance << " apart, square at "
    << s.square_angle << " deg";
  return o.str();
}

}  // namespace

TEST_CASE("square twist: two stable states, folded and unfolded, with a bending barrier between them",
          "[generators][square-twist][bistable]") {
  Twist t;
  const PathResult path = solve_path(t.sc.model, t.sc.bc, t.w.path);
  INFO(path.summary.message);
  REQUIRE(path.summary.ok());
  const auto& st = path.states;
  const BistabilityVerdict v = assess_bistability(t.sc, path);
  INFO(v.message);
  CHECK(v.bistable);
  const double nv = t.sc.bc.prescribed_norm();
  CHECK(v.displacement >= 0.95 * nv);  // at the end of the path: the flat sheet's corners

  const double flat_distance = 4 * std::sqrt(2.0);  // |S2 - S0| of the flat 4 x 4 sheet
  const State folded = release(t.sc, Eigen::VectorXd::Zero(t.sc.model.num_dofs()));
  const State unfolded = release(t.sc, st.back().u);  // the flat sheet's corners
  INFO("folded: " << describe(folded));
  INFO("unfolded: " << describe(unfolded));
  for (const State* s : {&folded, &unfolded}) {
    REQUIRE(s->converged);
    CHECK(s->min_eigenvalue > 1e-3);  // stable: a strict minimum
    CHECK(s->reversed_valleys == 0);  // the valleys folded the way their assignment says
    CHECK(s->energy.bar < 0.02 * s->energy.total());
  }
  // Folded: every crease within 4 degrees of 180, in its sense. Unfolded: within 12 degrees of
  // flat, the valleys 3 to 11 degrees in their sense, the mountains hardly folded (two of them
  // 3 to 4 degrees the other way, at the vertices C0 and C2).
  CHECK(folded.reversed == 0);
  CHECK(folded.min_fold_deg >= 176);
  CHECK(unfolded.max_fold_deg <= 12);
  CHECK(unfolded.reversed <= 2);
  CHECK(folded.corner_distance == Approx(0.5 * flat_distance).epsilon(0.01));
  CHECK(unfolded.corner_distance >= 0.98 * flat_distance);
  double turn = unfolded.square_angle - folded.square_angle;
  while (turn > 180) turn -= 360;
  while (turn < -180) turn += 360;
  CHECK(std::abs(std::abs(turn) - 120) <= 2);  // 180 - 2 * twist
  CHECK(std::abs(v.energy - unfolded.energy.total()) <= 1e-6 * unfolded.energy.total());

  // The barrier: a bending state on the path, well above both wells.
  double barrier = 0;
  for (const auto& s : st)
    if (s.energy.bend > 0.5 * s.energy.total()) barrier = std::max(barrier, s.energy.total());
  INFO("bending barrier " << barrier);
  CHECK(barrier >= 4 * std::max(folded.energy.total(), unfolded.energy.total()));
}

// Whether the folded state is stable: released from the flat-folded start, the sheet stays
// folded at a strict minimum (a stable state), or no folded equilibrium is found.
bool folded_stable(const std::string& twist, const std::string& k_fold) {
  Twist t({"pattern.params.twist=" + twist, "materials.fold.k=" + k_fold});
  const State s = release(t.sc, Eigen::VectorXd::Zero(t.sc.model.num_dofs()));
  INFO("twist " << twist << ", K_fold " << k_fold << ": converged " << s.converged << ", " << describe(s));
  return s.converged && s.min_eigenvalue > 1e-3 && s.reversed == 0 && s.min_fold_deg >= 135;
}

TEST_CASE("square twist: the folded state needs stiff panels, the more so the larger the twist",
          "[generators][square-twist][bistable]") {
  // K_bend = 1, K_bend / K_fold = 1 / K_fold. Measured: stable down to 1 at 10 and 20 degrees,
  // down to 2.5 (not at 2) at 30, not at 10 at 40 (docs/patterns.md).
  CHECK(folded_stable("40", "0.01"));
  CHECK_FALSE(folded_stable("40", "0.1"));
  CHECK(folded_stable("30", "0.1"));
  CHECK(folded_stable("30", "0.2"));
  CHECK_FALSE(folded_stable("30", "1"));
  CHECK(folded_stable("20", "0.1"));
  CHECK(folded_stable("10", "1"));
}
