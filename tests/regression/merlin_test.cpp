// Number-for-number agreement with MERLIN (reference runs in tests/data/merlin/, produced by
// MERLIN v1 and MERLIN2 under GNU Octave; see the # header lines of each CSV).
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "design/design.h"
#include "model/elements.h"

#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

std::vector<std::vector<double>> read_csv(const std::string& file) {
  std::ifstream in(file);
  REQUIRE(in.good());
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

DesignEvaluation run_analysis(const std::string& workflow, PluginLoader& loader) {
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + workflow, {}, loader);
  SceneBuilder sb(loader, w.scene);
  return evaluate_design(sb, {}, {}, w.path, Eigen::VectorXd(0), false);
}

// |a - b| <= rel * max(|b|, floor): relative agreement, with a floor for values that pass
// through zero (stated per use).
bool close(double a, double b, double rel, double floor) {
  return std::abs(a - b) <= rel * std::max(std::abs(b), floor);
}

}  // namespace

TEST_CASE("MERLIN2 unit cell, displacement control: energies, reaction and hinge angles per step", "[merlin][m2]") {
  PluginLoader loader;
  const DesignEvaluation ev = run_analysis("merlin-unitcell.yaml", loader);
  REQUIRE(ev.ok);
  const auto ref = read_csv(std::string(ORISTUDIO_REFERENCE_DIR) + "/merlin/m2_unitcell_A_N4B5_history.csv");
  const auto angles = read_csv(std::string(ORISTUDIO_REFERENCE_DIR) + "/merlin/m2_unitcell_A_N4B5_angles.csv");
  REQUIRE(ev.path.states.size() == ref.size());  // 150 increments + the undeformed state
  REQUIRE(angles.size() == ref.size());
  // MERLIN's hinge lists [j k i l], 1-based, from the header of the angles file.
  const int hinges[8][4] = {{4, 2, 1, 5}, {4, 8, 7, 5}, {5, 3, 2, 6}, {5, 9, 8, 6},
                            {2, 5, 3, 4}, {4, 5, 2, 8}, {5, 6, 3, 9}, {5, 8, 4, 9}};
  const Model& m = ev.scene.model;
  double worst = 0;
  for (size_t k = 1; k < ref.size(); ++k) {
    const PathState& s = ev.path.states[k];
    const auto& r = ref[k];
    // MERLIN converges to |du| <= 1e-6; the energies then agree to ~1e-6 relative. Floor: 1e-3
    // of the final value of each column, for the smallest early-step values.
    const double E_floor = 1e-3 * ref.back()[3], bar_floor = 1e-3 * ref.back()[4];
    CHECK(std::abs(s.displacement + r[1]) < 1e-12);
    CHECK(close(s.energy.total(), r[3], 1e-5, E_floor));
    CHECK(close(s.energy.bar, r[4], 1e-5, bar_floor));
    CHECK(close(s.energy.fold, r[5], 1e-5, 1e-3 * ref.back()[5]));
    CHECK(close(s.energy.bend, r[6], 1e-5, 1e-3 * ref.back()[6]));
    // Our reaction is dE/d(displacement) along the imposed motion (-z): MERLIN's Fhis_1.
    CHECK(close(s.reaction, r[2], 1e-5, 1e-3 * std::abs(ref.back()[2])));
    worst = std::max(worst, std::abs(s.energy.total() - r[3]) / std::max(r[3], E_floor));
    for (int h = 0; h < 8; ++h) {
      auto P = [&](int node1) {
        const int n = node1 - 1;
        return Eigen::Vector3d(m.X0[3 * n] + s.u[3 * n], m.X0[3 * n + 1] + s.u[3 * n + 1],
                               m.X0[3 * n + 2] + s.u[3 * n + 2]);
      };
      const double th =
          dihedral_angle(P(hinges[h][0]), P(hinges[h][1]), P(hinges[h][2]), P(hinges[h][3]), nullptr, nullptr);
      CHECK(close(th, angles[k][2 + h], 1e-5, 1.0));
    }
  }
  WARN("largest relative difference of E_total from MERLIN2: " << worst);
}

TEST_CASE("MERLIN v1 Miura 5x5 pop-through, MGDCM load control: limit point and energy split",
          "[merlin][m1][load-control]") {
  PluginLoader loader;
  const DesignEvaluation ev = run_analysis("merlin-miura5x5.yaml", loader);
  REQUIRE(ev.ok);
  const auto ref = read_csv(std::string(ORISTUDIO_REFERENCE_DIR) + "/merlin/m1_miura5x5_bistable_history.csv");
  const auto& st = ev.path.states;
  // Triangulation sizes as MERLIN's: 121 nodes, 320 bars, 180 folds + 100 bends, 343 free dofs.
  CHECK(ev.scene.model.num_nodes() == 121);
  CHECK(ev.scene.model.bars.size() == 320);
  CHECK(ev.scene.model.hinges.size() == 280);
  CHECK(ev.path.free_dofs.size() == 343);
  // The limit point: the first maximum of the load factor, 2.3118 in MERLIN.
  size_t kmax = 1;
  while (kmax + 1 < st.size() && st[kmax + 1].load_factor > st[kmax].load_factor) ++kmax;
  CHECK(std::abs(st[kmax].load_factor - 2.3118) <= 1e-4 * 2.3118);
  // The path passes the limit point, the load reverses (snap-through) and the displacement
  // turns back (snap-back) before the structure stiffens again.
  double lam_min = 0, uz_min_before = 0;
  bool snap_back = false;
  for (size_t k = 1; k < st.size(); ++k) {
    lam_min = std::min(lam_min, st[k].load_factor);
    if (st[k].displacement < uz_min_before) uz_min_before = st[k].displacement;
    if (st[k].displacement > uz_min_before + 0.1) snap_back = true;
  }
  CHECK(lam_min < -1.0);
  CHECK(snap_back);
  // Energy split along the path, interpolated on the load-node displacement within each
  // monotone stretch of MERLIN's curve; 1e-4 relative (floor: 1e-3 of the column's maximum).
  double emax[4] = {0, 0, 0, 0};
  for (const auto& r : ref)
    for (int c = 0; c < 4; ++c) emax[c] = std::max(emax[c], r[3 + c]);
  int compared = 0;
  for (size_t i = 1; i < ref.size(); ++i) {
    const double uz = ref[i][2], lam = ref[i][1];
    // Our segment containing uz whose load factor is nearest MERLIN's (the curve is not a
    // function of uz: the same uz is passed up to three times).
    double best = 1e300;
    double E[4] = {0, 0, 0, 0};
    for (size_t k = 1; k < st.size(); ++k) {
      const double a = st[k - 1].displacement, b = st[k].displacement;
      // The turning points of MERLIN's curve are printed to 12 digits: allow 1e-9 beyond ours.
      if (uz < std::min(a, b) - 1e-9 || uz > std::max(a, b) + 1e-9 || a == b) continue;
      const double t = std::min(1.0, std::max(0.0, (uz - a) / (b - a)));
      const double l = st[k - 1].load_factor + t * (st[k].load_factor - st[k - 1].load_factor);
      if (std::abs(l - lam) < best) {
        best = std::abs(l - lam);
        auto mix = [&](double x0, double x1) { return x0 + t * (x1 - x0); };
        E[0] = mix(st[k - 1].energy.total(), st[k].energy.total());
        E[1] = mix(st[k - 1].energy.bar, st[k].energy.bar);
        E[2] = mix(st[k - 1].energy.fold, st[k].energy.fold);
        E[3] = mix(st[k - 1].energy.bend, st[k].energy.bend);
      }
    }
    INFO("MERLIN increment " << i << " uz " << uz << " lambda " << lam);
    REQUIRE(best < 0.05);
    for (int c = 0; c < 4; ++c) {
      INFO("MERLIN increment " << i << " column " << c);
      CHECK(close(E[c], ref[i][3 + c], 1e-4, 1e-3 * emax[c]));
    }
    ++compared;
  }
  CHECK(compared == static_cast<int>(ref.size()) - 1);
}

TEST_CASE("Miura 5x5 under displacement control with stable tracking records the branch switches",
          "[m1][stable-tracking]") {
  PluginLoader loader;
  Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/miura5x5-popthrough.yaml",
                             {"analysis.increments=80"}, loader);
  SceneBuilder sb(loader, w.scene);
  const auto ev = evaluate_design(sb, {}, {}, w.path, Eigen::VectorXd(0), false);
  REQUIRE(ev.ok);
  int switches = 0;
  for (const auto& e : ev.path.events) {
    if (e.kind != "branch-switch") continue;
    ++switches;
    CHECK(e.energy_after < e.energy_before);  // the "sudden drop" of the energy
  }
  CHECK(switches >= 1);
  for (const auto& s : ev.path.states) CHECK(s.stable);  // every recorded state is stable
}
