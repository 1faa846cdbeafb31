// Bifurcation diagrams (core/src/path/bifurcation.cpp) on a model with a known pitchfork: a straight
// two-bar column with a rotational spring at its middle joint, compressed by moving its end.
//
// Closed form: on the straight branch each bar has length l = L - u/2 and force k_b (l - L); the
// lateral stiffness of the middle joint is 2 k_b (l - L) / l + 4 k / l^2 (geometric stiffness of
// both bars + the spring, whose angle changes by 2 w / l), so the column buckles at
//   k_b u (L - u/2) = 4 k,   u_c = L - sqrt(L^2 - 8 k / k_b).
// Two buckled branches (mirror images, w = +/-) leave the straight one there.
// Also: the CSV has the documented columns, options are validated, segments and step lookups
// are consistent, every recorded point is an equilibrium and the solutions of a step are distinct.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "path/bifurcation.h"
#include "model/model.h"

#include "support/test_arch.h"
#include "support/test_laws.h"

using namespace oristudio;

namespace {

const double kL = 1.0, kBar = 10.0, kSpr = 0.1, kTotal = 0.1;

Model make_column() {
  Model m;
  m.dim = 2;
  m.X0.resize(6);
  m.X0 << 0, 0, kL, 0, 2 * kL, 0;
  m.families = test::planar_families(kBar, kSpr);
  m.bars = {Bar{{0, 1}, 0, 0}, Bar{{1, 2}, 0, 0}};
  m.springs = {PlanarSpring{{0, 1, 2}, 1, 0}};
  m.update_rest_state();
  return m;
}

BoundaryConditions column_bc() {
  BoundaryConditions bc;
  bc.fixed = {0, 1, 5};            // node 0 pinned, node 2 on a roller (y held)
  bc.prescribed = {{4, -kTotal}};  // node 2 moves left by kTotal
  return bc;
}

double critical_displacement() { return kL - std::sqrt(kL * kL - 8 * kSpr / kBar); }

BifurcationOptions column_options() {
  BifurcationOptions o;
  o.steps = 50;
  o.max_branches = 8;
  o.max_energy = 1.0;  // the column's equilibria of interest store far less
  return o;
}

}  // namespace

TEST_CASE("bifurcation: options are validated", "[bifurcation]") {
  std::string err;
  BifurcationOptions o;
  CHECK(o.IsValid(&err));
  o.steps = 0;
  CHECK_FALSE(o.IsValid(&err));
  CHECK(err.find("steps") != std::string::npos);
  o = BifurcationOptions();
  o.perturbations = {0.1, -1};
  CHECK_FALSE(o.IsValid(&err));
  CHECK(err.find("perturbations") != std::string::npos);
  o = BifurcationOptions();
  o.deflation_power = 0.5;
  CHECK_FALSE(o.IsValid(&err));
  o = BifurcationOptions();
  o.max_branches = 0;
  CHECK_FALSE(o.IsValid(&err));
  // Invalid options and missing displacement control are reported, not thrown.
  const Model m = make_column();
  o = BifurcationOptions();
  o.search_every = 0;
  CHECK(trace_bifurcation(m, column_bc(), o).summary.termination == Termination::Failed);
  BoundaryConditions no_disp = column_bc();
  no_disp.prescribed.clear();
  const auto d = trace_bifurcation(m, no_disp, BifurcationOptions());
  CHECK(d.summary.termination == Termination::Failed);
  CHECK(d.summary.message.find("prescribed") != std::string::npos);
}

TEST_CASE("bifurcation: the column's pitchfork at the closed-form load", "[bifurcation]") {
  const Model m = make_column();
  const BoundaryConditions bc = column_bc();
  const BifurcationOptions o = column_options();
  const BifurcationDiagram d = trace_bifurcation(m, bc, o);
  INFO(d.summary.message);
  REQUIRE(d.summary.termination == Termination::Converged);
  REQUIRE(d.branches.size() >= 3);
  const double uc = critical_displacement();  // 0.040834
  const double du = kTotal / o.steps;

  // Branch 0 is the straight column: y of the middle joint stays 0; stable before u_c,
  // unstable after (to within one step).
  const Branch& b0 = d.branches[0];
  REQUIRE(b0.points.size() == static_cast<size_t>(o.steps + 1));
  CHECK(b0.end == "end");
  for (const auto& p : b0.points) {
    CHECK(std::abs(p.u[3]) < 1e-9);
    CHECK(p.u[2] == Approx(-p.displacement / 2).margin(1e-9));
    if (p.displacement < uc - du) CHECK(p.stable);
    if (p.displacement > uc + du) CHECK_FALSE(p.stable);
  }
  // The lowest eigenvalue is the closed-form lateral stiffness (sign and value).
  for (const auto& p : b0.points) {
    const double l = kL - p.displacement / 2;
    const double kyy = 2 * kBar * (l - kL) / l + 4 * kSpr / (l * l);
    const double kxx = 2 * kBar;  // axial stiffness of the two bars in series at the joint
    CHECK(p.min_eigenvalue == Approx(std::min(kyy, kxx)).margin(1e-7));
  }

  // Two buckled branches leave the straight one at u_c: joined to branch 0, mirror images,
  // stable, storing less energy than the straight column at the same displacement.
  std::vector<const Branch*> buckled;
  for (const auto& b : d.branches)
    if (b.id != 0 && b.joined && b.parent == 0) buckled.push_back(&b);
  REQUIRE(buckled.size() == 2);
  for (const Branch* b : buckled) {
    INFO("branch " << b->id);
    CHECK(std::abs(b->points.front().displacement - uc) <= 1.5 * du);
    CHECK(b->points.back().step == o.steps);
    for (size_t k = 1; k < b->points.size(); ++k) {
      const auto& p = b->points[k];
      CHECK(std::abs(p.u[3]) > 1e-6);
      CHECK(p.stable);
      CHECK(p.energy.total() < b0.points[p.step].energy.total());
    }
  }
  const Branch& a = *buckled[0];
  const Branch& b = *buckled[1];
  REQUIRE(a.points.size() == b.points.size());
  for (size_t k = 0; k < a.points.size(); ++k) {
    CHECK(a.points[k].energy.total() == Approx(b.points[k].energy.total()).epsilon(1e-9));
    CHECK(a.points[k].u[3] == Approx(-b.points[k].u[3]).margin(1e-9));
  }
  // The segments for plotting: branch 0 is stable then unstable.
  const auto segs = stability_segments(d);
  int b0_segments = 0;
  for (const auto& s : segs) b0_segments += s.branch == 0;
  CHECK(b0_segments == 2);
}

TEST_CASE("bifurcation: every point is a distinct equilibrium, steps are consistent", "[bifurcation]") {
  const Model m = make_column();
  const BoundaryConditions bc = column_bc();
  const BifurcationOptions o = column_options();
  const BifurcationDiagram d = trace_bifurcation(m, bc, o);
  REQUIRE(d.summary.termination == Termination::Converged);
  const auto free = bc.free_dofs(m.num_dofs());
  size_t total = 0;
  for (const auto& b : d.branches) {
    REQUIRE_FALSE(b.points.empty());
    for (size_t k = 0; k < b.points.size(); ++k) {
      const auto& p = b.points[k];
      ++total;
      if (k > 0) CHECK(p.step == b.points[k - 1].step + 1);
      CHECK(p.load_factor == Approx(static_cast<double>(p.step) / o.steps));
      CHECK(p.u[4] == Approx(-kTotal * p.load_factor).margin(1e-14));
      CHECK(p.u[0] == 0);
      CHECK(p.u[1] == 0);
      CHECK(p.u[5] == 0);
      Eigen::VectorXd g;
      m.energy_gradient_hessian(p.u, &g, nullptr);
      for (int f : free) CHECK(std::abs(g[f]) < 1e-8);
      CHECK(p.energy.total() == Approx(m.energy(p.u).total()).margin(1e-14));
      // Reaction: dE/d(displacement) along the imposed direction (-x at node 2).
      CHECK(p.reaction == Approx(-g[4]).margin(1e-12));
    }
  }
  // Solutions at one step are distinct, except the shared join / merge copies.
  for (int s = 0; s <= o.steps; ++s) {
    const auto at = points_at_step(d, s);
    for (size_t i = 0; i < at.size(); ++i)
      for (size_t j = i + 1; j < at.size(); ++j) {
        const auto& bi = d.branches[at[i].first];
        const auto& bj = d.branches[at[j].first];
        const bool shared = (bi.joined && at[i].second == 0) || (bj.joined && at[j].second == 0) ||
                            (bi.end == "merged" && at[i].second + 1 == static_cast<int>(bi.points.size())) ||
                            (bj.end == "merged" && at[j].second + 1 == static_cast<int>(bj.points.size()));
        if (shared) continue;
        const double dist = (bi.points[at[i].second].u - bj.points[at[j].second].u).norm();
        CHECK(dist > o.same_solution_tolerance * d.size);
      }
  }
  size_t counted = 0;
  for (int s = 0; s <= o.steps; ++s) counted += points_at_step(d, s).size();
  CHECK(counted == total);
}

TEST_CASE("bifurcation: CSV columns and plotting segments", "[bifurcation][csv]") {
  const Model m = make_column();
  const BifurcationDiagram d = trace_bifurcation(m, column_bc(), column_options());
  REQUIRE(d.summary.termination == Termination::Converged);
  size_t total = 0;
  for (const auto& b : d.branches) total += b.points.size();

  const std::string header =
      "branch,parent,point,step,load_factor,displacement,energy,E_bar,E_spring,E_fold,E_bend,reaction,"
      "min_eigenvalue,stable";
  for (bool state : {false, true}) {
    std::istringstream in(to_csv(d, state));
    std::string line;
    REQUIRE(std::getline(in, line));
    if (!state) {
      CHECK(line == header);
    } else {
      CHECK(line == header + ",u0,u1,u2,u3,u4,u5");
    }
    const size_t ncols = std::count(line.begin(), line.end(), ',') + 1;
    size_t rows = 0;
    std::vector<std::string> cells;
    while (std::getline(in, line)) {
      ++rows;
      CHECK(static_cast<size_t>(std::count(line.begin(), line.end(), ',') + 1) == ncols);
      std::istringstream ls(line);
      std::string c;
      cells.clear();
      while (std::getline(ls, c, ',')) cells.push_back(c);
      REQUIRE(cells.size() == ncols);
      CHECK((cells[13] == "0" || cells[13] == "1"));
      // energy = sum of the buckets
      const double e = std::stod(cells[6]);
      const double sum = std::stod(cells[7]) + std::stod(cells[8]) + std::stod(cells[9]) + std::stod(cells[10]);
      CHECK(e == Approx(sum).margin(1e-15));
    }
    CHECK(rows == total);
  }
  // First data row: branch 0, the undeformed state.
  {
    std::istringstream in(to_csv(d));
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    CHECK(line.rfind("0,-1,0,0,0,0,0,", 0) == 0);
  }

  // Segments: constant stability, every point of every branch covered, boundaries shared.
  const auto segs = stability_segments(d, "energy");
  size_t covered = 0;
  for (size_t k = 0; k < segs.size(); ++k) {
    const auto& s = segs[k];
    REQUIRE(s.x.size() == s.y.size());
    REQUIRE_FALSE(s.x.empty());
    const bool continues = k > 0 && segs[k - 1].branch == s.branch;
    covered += s.x.size() - (continues ? 1 : 0);
    if (continues) {
      CHECK(s.stable != segs[k - 1].stable);
      CHECK(s.x.front() == segs[k - 1].x.back());
      CHECK(s.y.front() == segs[k - 1].y.back());
    }
  }
  CHECK(covered == total);
  const auto rsegs = stability_segments(d, "reaction");
  CHECK(rsegs.size() == segs.size());
  CHECK_THROWS_AS(stability_segments(d, "moment"), std::invalid_argument);
}
