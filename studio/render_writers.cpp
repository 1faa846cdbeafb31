// The writers backed by the render layer: VTU/PVD series and PNG frames (plots: plot_writer.cpp),
// and their registration. This file is compiled only when the render layer is built.
#include "render_writers.h"

#include <cstdio>
#include <sstream>

#include <oristudio/atomic_file.h>

#include "finite.h"

namespace oristudio::studio {

bool RenderSession::available(OutputFiles& out) {
  if (!display_) {
    display_ = std::make_unique<render::DisplayGuard>();
    if (!display_->available()) out.warn("no PNG images: " + display_->message() + " (every other output is written)");
  }
  return display_->available();
}

std::vector<render::Frame> frames_of(const SceneInstance& sc, const PathResult& p) {
  std::vector<render::Frame> out;
  const Model& m = sc.model;
  std::vector<std::vector<int>> polys;
  if (!sc.pattern.faces.empty()) {
    try {
      for (const auto& t : triangulate(sc.pattern, PanelScheme::N4B5).triangles) polys.push_back({t[0], t[1], t[2]});
    } catch (...) {
    }
    // N5B8 adds centre nodes; draw the original faces instead so indices stay valid.
    if (m.num_nodes() != sc.pattern.num_nodes()) polys = sc.pattern.faces;
  }
  for (const auto& s : p.states) {
    render::Frame f;
    const int n = m.num_nodes();
    f.points = Eigen::MatrixXd::Zero(n, 3);
    Eigen::MatrixXd disp = Eigen::MatrixXd::Zero(n, 3);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < m.dim; ++c) {
        f.points(i, c) = m.X0[i * m.dim + c] + s.u[i * m.dim + c];
        disp(i, c) = s.u[i * m.dim + c];
      }
    f.point_data["displacement"] = disp;
    Eigen::VectorXd strain(m.bars.size());
    for (size_t b = 0; b < m.bars.size(); ++b) {
      f.lines.push_back({m.bars[b].n[0], m.bars[b].n[1]});
      strain[b] = (f.points.row(m.bars[b].n[1]) - f.points.row(m.bars[b].n[0])).norm() / m.bars[b].L0 - 1;
    }
    f.line_data["bar_strain"] = strain;
    f.polygons = polys;
    f.time = s.displacement;
    const std::string what = "frame " + std::to_string(out.size());
    require_finite(f.points, what + ", point coordinates");
    require_finite(disp, what + ", point data 'displacement'");
    require_finite(strain, what + ", cell data 'bar_strain'");
    out.push_back(std::move(f));
  }
  return out;
}

namespace {

/// vtu_<tag>/<tag>_NNNN.vtu and vtu_<tag>/<tag>.pvd per design.
class VtuWriter : public OutputWriter {
 public:
  const char* name() const override { return "vtu"; }
  void write(const RunResults& run, OutputFiles& out) override {
    for (const DesignOutput& d : run.designs()) {
      const std::string dir = out.path("vtu_" + d.tag);
      make_dirs(dir);
      for (const auto& f : render::write_vtu_series(frames_of(*d.scene, *d.path), dir, d.tag)) out.add(f);
    }
  }
};

/// frames_<tag>/<tag>_NNNN.png: every output.png.every-th state and the last.
class PngFramesWriter : public OutputWriter {
 public:
  explicit PngFramesWriter(std::shared_ptr<RenderSession> s) : session_(std::move(s)) {}
  const char* name() const override { return "png"; }
  void write(const RunResults& run, OutputFiles& out) override {
    if (run.designs().empty() || !session_->available(out)) return;
    const Workflow& w = *run.workflow;
    for (const DesignOutput& d : run.designs()) {
      const auto frames = frames_of(*d.scene, *d.path);
      const std::string dir = out.path("frames_" + d.tag);
      make_dirs(dir);
      render::SnapshotOptions so;
      so.width = w.output.width;
      so.height = w.output.height;
      so.bounds = render::frames_bounds(frames);
      for (size_t k = 0; k < frames.size(); ++k) {
        if (k % w.output.png_every != 0 && k + 1 != frames.size()) continue;
        char name[64];
        std::snprintf(name, sizeof(name), "/%s_%04zu.png", d.tag.c_str(), k);
        const PathState& s = d.path->states[k];
        std::ostringstream title;
        title << w.name << " (" << d.tag << "): " << run.axis.short_label() << " " << run.axis.at(s)
              << ", energy " << s.energy.total() << (s.stable ? "" : "  [unstable]");
        so.title = title.str();
        render::render_snapshot(frames[k], so, dir + name);
        out.add(dir + name);
        out.log().progress("rendering " + d.tag + " frame " + std::to_string(k + 1) + "/" + std::to_string(frames.size()));
      }
      out.log().end_progress();
    }
  }

 private:
  std::shared_ptr<RenderSession> session_;
};

}  // namespace

void add_render_writers(const OutputOptions& options, Writers& writers) {
  auto session = std::make_shared<RenderSession>();
  if (options.vtu) writers.push_back(std::make_unique<VtuWriter>());
  if (options.png) writers.push_back(std::make_unique<PngFramesWriter>(session));
  if (options.plots) writers.push_back(make_plot_writer(session));
}

}  // namespace oristudio::studio
