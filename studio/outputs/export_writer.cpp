// The export writer (docs/outputs.md, "Exports"): per design, export_<tag>/<tag>.fold (the
// crease pattern and its folded states) and export_<tag>/<tag>_NNNN.obj / .stl (the sheet at
// increment NNNN); per stage of a staged run, the same of its optimum under stage_MM/export_optimal.
#include <cstdio>
#include <sstream>

#include <oristudio/version.h>

#include "outputs/export_mesh.h"
#include "common/finite.h"
#include "outputs/outputs.h"

namespace oristudio::studio {

namespace {

// The increments output.mesh.states selects of a path of n states.
std::vector<int> mesh_increments(const OutputOptions& o, int n) {
  std::vector<int> k;
  if (o.mesh_states == "ends" && n > 1) k.push_back(0);
  if (o.mesh_states == "every")
    for (int i = 0; i + 1 < n; i += o.mesh_every) k.push_back(i);
  k.push_back(n - 1);
  return k;
}

std::string state_title(const RunResults& run, const PathState& s, int k) {
  std::ostringstream t;
  t << "increment " << k << ": " << run.axis.short_label() << " " << run.axis.at(s) << ", energy " << s.energy.total()
    << (s.stable ? "" : " [unstable]");
  return t.str();
}

class ExportWriter : public OutputWriter {
 public:
  const char* name() const override { return "exports"; }

  void write_stage(const RunResults& run, const StageRecord& s, OutputFiles& out) override {
    if (s.result.evaluation.ok)
      export_design(run, s.tag + "/export_optimal", "optimal", s.result.evaluation.scene, s.result.evaluation.path,
                    out);
  }

  void write(const RunResults& run, OutputFiles& out) override {
    for (const DesignOutput& d : run.designs()) export_design(run, "export_" + d.tag, d.tag, *d.scene, *d.path, out);
  }

 private:
  void export_design(const RunResults& run, const std::string& dir, const std::string& tag, const SceneInstance& scene,
                     const PathResult& path, OutputFiles& out) {
    const Workflow& w = *run.workflow;
    const OutputOptions& o = w.output;
    const int n = static_cast<int>(path.states.size());
    if (n == 0) return;
    std::string why;
    const auto sheet = sheet_surface(scene, w.scene.model_options.panels, &why);
    if (!sheet) {
      if (!warned_) out.warn("no FOLD, OBJ or STL export: " + why);
      warned_ = true;
      return;
    }
    std::vector<Eigen::MatrixXd> X(n);
    auto coords = [&](int k) -> const Eigen::MatrixXd& {
      if (X[k].size() == 0) {
        X[k] = deformed_nodes(scene.model, path.states[k]);
        require_finite(X[k], tag + " increment " + std::to_string(k) + ", node coordinates");
      }
      return X[k];
    };
    const std::string base = dir + "/" + tag;
    if (o.fold) {
      std::vector<FoldFrame> frames;
      for (int k = 1; k < n; ++k) {
        if (k % o.fold_every != 0 && k + 1 != n) continue;
        const PathState& s = path.states[k];
        nlohmann::json extra = {{"oristudio:increment", k},
                                {"oristudio:load_factor", s.load_factor},
                                {"oristudio:displacement", run.axis.at(s)},  // what the profiles show
                                {"oristudio:energy", s.energy.total()},
                                {"oristudio:stable", s.stable}};
        frames.push_back({coords(k), state_title(run, s, k), extra});
      }
      const std::string title = w.name + " (" + tag + ")";
      out.write(base + ".fold", fold_document(scene, *sheet, title, frames).dump() + "\n");
      if (o.fold_simulator && !frames.empty())
        out.write(base + "_simulator.fold", fold_simulator_document(scene, *sheet, title, frames.back()).dump() + "\n");
    }
    if (!o.obj && !o.stl) return;
    for (int k : mesh_increments(o, n)) {
      const TriangleMesh mesh = sheet_mesh(*sheet, coords(k), o.mesh_thickness);
      std::ostringstream header;
      header << "OriStudio " << ORISTUDIO_VERSION_STRING << ": " << w.name << " (" << tag << "), "
             << state_title(run, path.states[k], k);
      if (o.mesh_thickness > 0) header << ", thickness " << o.mesh_thickness;
      char name[32];
      std::snprintf(name, sizeof(name), "_%04d", k);
      if (o.obj) out.write(base + name + ".obj", obj_text(mesh, header.str()));
      if (o.stl) out.write(base + name + ".stl", stl_binary(mesh, header.str()));
    }
  }

  bool warned_ = false;
};

}  // namespace

std::unique_ptr<OutputWriter> make_export_writer() { return std::make_unique<ExportWriter>(); }

}  // namespace oristudio::studio
