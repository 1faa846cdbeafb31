// MERLIN2 at its defaults (N5B8, MaterCalib = 'auto'), number for number: the unit cell run of
// tests/data/merlin/m2_unitcell_A_N5B8_* (MERLIN2 v1.1 under GNU Octave; see the CSV headers)
// through workflows/merlin2-unitcell-auto.yaml, whose model is one line
// (model.calibration: merlin2-auto). Per step: the energy of each family, the reaction and
// every hinge angle (MERLIN's own hinge node lists, read from the header of the angles file).
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>

#include "design/design.h"
#include "path/solver.h"

#include "model/elements.h"

#include "support/reference_csv.h"
#include "support/design_fd.h"
#include "workflow/workflow.h"

using namespace oristudio;
using namespace oristudio::studio;

namespace {

// MERLIN's hinge lists "name=[j k i l]" (1-based) from the '#' header of an angles file.
std::vector<std::array<int, 4>> merlin_hinges(const std::string& name) {
  std::ifstream in(std::string(ORISTUDIO_REFERENCE_DIR) + "/merlin/" + name);
  REQUIRE(in.good());
  std::vector<std::array<int, 4>> out;
  std::string line;
  const std::regex re("(bend|fold)\\d+=\\[\\s*(\\d+)\\s+(\\d+)\\s+(\\d+)\\s+(\\d+)\\s*\\]");
  while (std::getline(in, line) && !line.empty() && line[0] == '#')
    for (std::sregex_iterator it(line.begin(), line.end(), re), end; it != end; ++it)
      out.push_back({std::stoi((*it)[2]), std::stoi((*it)[3]), std::stoi((*it)[4]), std::stoi((*it)[5])});
  return out;
}

// Relative differences from the reference, per step (index = increment): the family energies
// E_total, E_bar, E_fold, E_bend, the reaction, and the largest over every hinge angle.
struct Differences {
  std::vector<std::array<double, 6>> step;
  double worst(int column, size_t from = 1) const {
    double w = 0;
    for (size_t k = from; k < step.size(); ++k) w = std::max(w, step[k][column]);
    return w;
  }
};

constexpr const char* kColumns[6] = {"E_total", "E_bar", "E_fold", "E_bend", "reaction", "hinge angle"};

// Where the studio's model and MERLIN2's have the same rest angles, per column: 1e-9, the hinge
// angles 1e-10, and E_bar 5e-8, since MERLIN2's Ogden energy, (lambda^5 - 1)/5 - (lambda - 1),
// cancels to 1e-16 absolute, 2.6e-8 of the bar energy at step 1 (its strains there recomputed
// exactly: tests/data/merlin/octave/m2_run.m, docs/merlin.md).
constexpr double kSameRestTolerance[6] = {1e-9, 5e-8, 1e-9, 1e-9, 1e-9, 1e-10};

// MERLIN's node numbers (1-based) -> the studio's, by position (MERLIN numbers the N5B8 centres
// in its own panel order), from the final-nodes file (reference and final coordinates).
std::vector<int> merlin_to_ours(const Model& m) {
  const auto nodes = test::read_csv("m2_unitcell_A_N5B8_final_nodes.csv");
  REQUIRE(static_cast<int>(nodes.size()) == m.num_nodes());
  std::vector<int> ours(nodes.size(), -1);
  for (size_t a = 0; a < nodes.size(); ++a)
    for (int n = 0; n < m.num_nodes(); ++n)
      if ((Eigen::Vector3d(nodes[a][1], nodes[a][2], nodes[a][3]) - m.X0.segment<3>(3 * n)).norm() < 1e-9) ours[a] = n;
  for (int n : ours) REQUIRE(n >= 0);
  return ours;
}

// The angle of the hinge MERLIN lists as [j k i l] in the studio's model at displacement u.
double merlin_theta(const Model& m, const std::vector<int>& ours, const std::array<int, 4>& q,
                    const Eigen::VectorXd& u) {
  auto P = [&](int node1) {
    return Eigen::Vector3d(m.X0.segment<3>(3 * ours[node1 - 1]) + u.segment<3>(3 * ours[node1 - 1]));
  };
  return dihedral_angle(P(q[0]), P(q[1]), P(q[2]), P(q[3]), nullptr, nullptr);
}

// MERLIN2's 'AsIs' rest angles (row 0 of its angles file, radians) as the workflow key
// model.bend_rest_angles takes them: degrees, one per bending hinge of the studio's model in its
// order, each measured as the studio orients that hinge (found from MERLIN's final state, since
// at the flat rest state both orientations read pi).
std::vector<double> merlin_bend_rest_degrees(const Model& m, const std::string& ref_prefix) {
  const auto angles = test::read_csv(ref_prefix + "_angles.csv");
  const auto hinges = merlin_hinges(ref_prefix + "_angles.csv");
  const auto nodes = test::read_csv("m2_unitcell_A_N5B8_final_nodes.csv");
  const std::vector<int> ours = merlin_to_ours(m);
  Eigen::VectorXd uf = Eigen::VectorXd::Zero(m.num_dofs());
  for (size_t a = 0; a < nodes.size(); ++a)
    for (int c = 0; c < 3; ++c) uf[3 * ours[a] + c] = nodes[a][4 + c] - nodes[a][1 + c];
  std::vector<double> out;
  for (const auto& h : m.hinges) {
    if (m.families[h.family].name != "bend") continue;
    double rest = std::nan("");
    for (size_t q = 0; q < hinges.size(); ++q) {
      const int j = ours[hinges[q][0] - 1], k = ours[hinges[q][1] - 1];
      if (!((h.n[0] == j && h.n[1] == k) || (h.n[0] == k && h.n[1] == j))) continue;
      auto X = [&](int n) { return Eigen::Vector3d(m.X0.segment<3>(3 * n) + uf.segment<3>(3 * n)); };
      const double mine = dihedral_angle(X(h.n[0]), X(h.n[1]), X(h.n[2]), X(h.n[3]), nullptr, nullptr);
      const bool same = std::abs(mine - merlin_theta(m, ours, hinges[q], uf)) < 1e-6;
      rest = same ? angles[0][2 + q] : 2 * M_PI - angles[0][2 + q];
    }
    REQUIRE(std::isfinite(rest));
    out.push_back(rest * 180 / M_PI);
  }
  return out;
}

// `--set model.bend_rest_angles=[...]` with every digit of each angle.
std::string angles_edit(const std::vector<double>& degrees) {
  std::string s = "model.bend_rest_angles=[";
  char buf[40];
  for (size_t k = 0; k < degrees.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%.17g", k ? "," : "", degrees[k]);
    s += buf;
  }
  return s + "]";
}

// Runs workflows/merlin2-unitcell-auto.yaml (with `edits`, as --set gives them) and compares it
// with the MERLIN2 run `ref_prefix` (file prefix in tests/data/merlin), step by step. With
// `merlin_rest`, the bending hinges rest at the angles MERLIN2 computed for them (row 0 of its
// angles file), given through the workflow's own key (model.bend_rest: list), instead of the
// studio's exact ones.
Differences compare_unit_cell(bool merlin_rest, const std::string& ref_prefix = "m2_unitcell_A_N5B8",
                              std::vector<std::string> edits = {}) {
  const std::string file = std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/merlin2-unitcell-auto.yaml";
  PluginLoader loader;
  if (merlin_rest) {
    Workflow w0 = load_workflow(file, edits, loader);
    const SceneInstance s0 = SceneBuilder(loader, w0.scene).build();
    const std::vector<double> rest = merlin_bend_rest_degrees(s0.model, ref_prefix);
    REQUIRE(rest.size() == 16);
    edits.push_back("model.bend_rest=list");
    edits.push_back(angles_edit(rest));
  }
  Workflow w = load_workflow(file, edits, loader);
  SceneBuilder sb(loader, w.scene);
  SceneInstance scene = sb.build();
  const Model& m = scene.model;
  // MERLIN2's sizes: 13 nodes, 28 bars, 4 folds, 16 bends.
  CHECK(m.num_nodes() == 13);
  CHECK(m.bars.size() == 28);
  CHECK(m.hinges.size() == 20);
  const auto ref = test::read_csv(ref_prefix + "_history.csv");
  const auto angles = test::read_csv(ref_prefix + "_angles.csv");
  const auto hinges = merlin_hinges(ref_prefix + "_angles.csv");
  REQUIRE(hinges.size() == 20);
  REQUIRE(angles.size() == ref.size());
  const std::vector<int> ours = merlin_to_ours(m);
  auto theta = [&](const std::array<int, 4>& q, const Eigen::VectorXd& u) { return merlin_theta(m, ours, q, u); };
  const PathResult path = solve_path(m, scene.bc, w.path);
  REQUIRE(path.summary.ok());
  REQUIRE(path.states.size() == ref.size());  // 150 increments + the undeformed state
  const int cols[5] = {3, 4, 5, 6, 2};        // E_total, E_bar, E_fold, E_bend, Fhis_1
  Differences d;
  d.step.assign(ref.size(), {0, 0, 0, 0, 0, 0});
  for (size_t k = 1; k < ref.size(); ++k) {
    const PathState& s = path.states[k];
    CHECK(std::abs(s.displacement + ref[k][1]) < 1e-12);
    // Our reaction is dE/d(displacement) along the imposed motion (-z): MERLIN's Fhis_1.
    const double v[5] = {s.energy.total(), s.energy.bar, s.energy.fold, s.energy.bend, s.reaction};
    for (int c = 0; c < 5; ++c) d.step[k][c] = std::abs(v[c] - ref[k][cols[c]]) / std::abs(ref[k][cols[c]]);
    for (size_t h = 0; h < hinges.size(); ++h)
      d.step[k][5] = std::max(d.step[k][5], std::abs(theta(hinges[h], s.u) - angles[k][2 + h]) / angles[k][2 + h]);
  }
  return d;
}

}  // namespace

// The model is MERLIN2's: with the rest angles MERLIN2 computed, every value of every step
// agrees (measured: E_bar 1.5e-8 at step 1, its rest angles printed to 12 digits; every other
// column <= 2.7e-10).
TEST_CASE("MERLIN2 unit cell, N5B8 'auto', with MERLIN2's own bend rest angles: every step to 1e-9, bars 5e-8",
          "[merlin][m2][auto]") {
  const Differences d = compare_unit_cell(true);
  for (int c = 0; c < 6; ++c) {
    INFO(kColumns[c]);
    CHECK(d.worst(c) <= kSameRestTolerance[c]);
    WARN("largest relative difference of " << kColumns[c] << " from MERLIN2 (its rest angles): " << d.worst(c));
  }
}

// The workflow as a user runs it. MERLIN2 computes the rest angles of the bending hinges by
// acos (FoldKe.m), which on these flat panels puts them up to 3.0e-8 rad off pi (row 0 of its
// angles file: acos of a cosine 1, 3 or 4 units of 2^-53 above -1); the studio's are pi to
// rounding. That offset is a fixed pre-rotation, so its effect falls as 1/step: 7.4e-6 at step
// 1 (E_fold), <= 1e-6 from step 7 on, 5e-8 at the end. MERLIN2's own run with exact rest angles
// differs from its 'AsIs' run by the same amounts (next test).
TEST_CASE(
    "MERLIN2 unit cell, N5B8 'auto' (workflow): every hinge angle to 1e-8, energies and reaction "
    "to 1e-6 from step 7",
    "[merlin][m2][auto]") {
  const Differences d = compare_unit_cell(false);
  for (int c = 0; c < 5; ++c) {
    INFO(kColumns[c]);
    CHECK(d.worst(c, 7) <= 1e-6);
    CHECK(d.worst(c) <= 1e-5);
    CHECK(d.step.back()[c] <= 1e-7);
    WARN("largest relative difference of " << kColumns[c] << " from MERLIN2: " << d.worst(c) << " (from step 7: "
                                           << d.worst(c, 7) << ", at the end: " << d.step.back()[c] << ")");
  }
  CHECK(d.worst(5) <= 1e-8);
  WARN("largest relative difference of a hinge angle from MERLIN2: " << d.worst(5));
}

// The cause of the step-1 difference above, shown with MERLIN2 itself: its own run with
// ZeroBend = 'Flat' (every bend at rest at pi exactly; m2_unitcell_A_N5B8_flat_*, made by
// tests/data/merlin/octave/m2_unitcell_flat.m) differs from its 'AsIs' run by the same 7.4e-6
// at step 1, and the studio's workflow as a user runs it (as-is rest angles, exact) matches that
// run at every step; so does `model.bend_rest: flat`. Measured: E_bar 2.6e-8 (step 1), every
// other column <= 4.2e-10.
TEST_CASE("MERLIN2 unit cell, N5B8 'auto' (workflow) against MERLIN2's run with flat bends at rest, every step",
          "[merlin][m2][auto]") {
  for (const std::vector<std::string>& edits : {std::vector<std::string>{}, {"model.bend_rest=flat"}}) {
    INFO((edits.empty() ? "workflow as is" : edits[0]));
    const Differences d = compare_unit_cell(false, "m2_unitcell_A_N5B8_flat", edits);
    for (int c = 0; c < 6; ++c) {
      INFO(kColumns[c]);
      CHECK(d.worst(c) <= kSameRestTolerance[c]);
      WARN("largest relative difference of " << kColumns[c] << " from MERLIN2 with ZeroBend 'Flat'"
                                             << (edits.empty() ? "" : " (bend_rest: flat)") << ": " << d.worst(c)
                                             << " (step 1: " << d.step[1][c] << ")");
    }
  }
}

// MERLIN2's own examples from their input files run to the end of their paths: GMiura from the
// OBJ (our stand-in for GMiura_FreeformOri.obj, tests/data/obj/make_gmiura_obj.py) and the
// ConfigEggbox sheet; each under 'auto' with MERLIN2's sizes (N5B8: one centre per quad).
TEST_CASE("MERLIN2 examples run to the end of their paths: GMiura from its OBJ, ConfigEggbox, the unit cells",
          "[merlin][m2][auto]") {
  struct Case {
    const char* file;
    int nodes, hinges;
    double target;
  };
  // GMiura: 81 + 64 nodes, 4 bends per quad + 112 interior edges; eggbox: 25 + 16 nodes,
  // 64 bends + 24 folds.
  for (const Case& c : {Case{"merlin2-gmiura.yaml", 145, 64 * 4 + 112, -30}, Case{"merlin2-eggbox.yaml", 41, 88, -0.5},
                        Case{"merlin2-unitcell-auto.yaml", 13, 20, -0.75}, Case{"merlin-unitcell.yaml", 9, 8, -0.75}}) {
    INFO(c.file);
    PluginLoader loader;
    Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/" + c.file, {}, loader);
    SceneBuilder sb(loader, w.scene);
    SceneInstance scene = sb.build();
    CHECK(scene.model.num_nodes() == c.nodes);
    CHECK(static_cast<int>(scene.model.hinges.size()) == c.hinges);
    const auto t0 = std::chrono::steady_clock::now();
    const PathResult path = solve_path(scene.model, scene.bc, w.path);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    REQUIRE(path.summary.ok());
    // The path's displacement is the imposed motion's length along its direction.
    CHECK(std::abs(std::abs(path.states.back().displacement) - std::abs(c.target)) < 1e-12 * std::abs(c.target));
    CHECK(path.states.back().energy.total() > 0);
    WARN(c.file << ": " << path.states.size() - 1 << " increments, final energy " << path.states.back().energy.total()
                << " (bar " << path.states.back().energy.bar << ", fold " << path.states.back().energy.fold << ", bend "
                << path.states.back().energy.bend << "), reaction " << path.states.back().reaction << "; path "
                << seconds << " s (docs/merlin.md, Speed)");
  }
}

// A shape design under 'auto': the areas and stiffnesses follow the geometry (the model is
// rebuilt at every design) and the adjoint gradient differentiates them, centre nodes included.
TEST_CASE("MERLIN2 'auto' under a shape design: adjoint gradient over pattern parameters equals finite differences",
          "[merlin][m2][auto][adjoint][fd]") {
  PluginLoader loader;
  const Workflow w = load_workflow(std::string(ORISTUDIO_SOURCE_DIR) + "/workflows/merlin2-unitcell-auto.yaml",
                                   {"analysis.increments=20", "analysis.newton.residual_tolerance=1e-13",
                                    "analysis.newton.correction_tolerance=1e-13"},
                                   loader);
  SceneBuilder sb(loader, w.scene);
  std::vector<WeightedObjective> obj = {
      {"stored-energy", 1.0, std::shared_ptr<const Objective>(loader.make_objective("stored-energy", ParamSet{}))}};
  std::vector<DesignVariable> vars(2);
  vars[0].name = "gamma";
  vars[0].lower = 20;
  vars[0].upper = 40;
  vars[1].name = "a";
  vars[1].lower = 1.5;
  vars[1].upper = 2.5;
  const Eigen::Vector2d p(32, 2.1);
  const auto ev = evaluate_design(sb, vars, obj, w.path, p, true);
  REQUIRE(ev.ok);
  const Eigen::Vector2d fd = test::design_central_differences(sb, vars, obj, w.path, p, 1e-5 * p.cwiseAbs());
  INFO("adjoint " << ev.gradient.transpose() << "\n  fd " << fd.transpose());
  CHECK(fd.cwiseAbs().minCoeff() > 1e-4);
  CHECK((ev.gradient - fd).norm() <= 1e-6 * fd.norm());
  WARN("merlin2-auto design gradient: adjoint " << ev.gradient.transpose() << ", FD " << fd.transpose()
                                                << ", relative difference " << (ev.gradient - fd).norm() / fd.norm());
}
