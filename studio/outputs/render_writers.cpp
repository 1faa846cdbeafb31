// The writers backed by the render layer: VTU/PVD series and PNG frames (plots: plot_writer.cpp),
// and their registration. This file is compiled only when the render layer is built.
#include "outputs/render_writers.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "base/atomic_file.h"

#include "common/finite.h"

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
    } catch (...) {}
    // N5B8 adds centre nodes; draw the original faces instead so indices stay valid.
    if (m.num_nodes() != sc.pattern.num_nodes()) polys = sc.pattern.faces;
  }
  const FrameFieldMaps maps(m, polys);
  const std::vector<render::LineKind> kinds = line_kinds(sc);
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
    f.line_kinds = kinds;
    f.polygons = polys;
    add_energy_fields(maps, m, s.u, f);
    f.time = s.displacement;
    const std::string what = "frame " + std::to_string(out.size());
    require_finite(f.points, what + ", point coordinates");
    require_finite(disp, what + ", point data 'displacement'");
    require_finite(strain, what + ", cell data 'bar_strain'");
    for (const auto& [name, v] : f.polygon_data) require_finite(v, what + ", cell data '" + name + "'");
    for (const auto& [name, v] : f.line_data) require_finite(v, what + ", cell data '" + name + "'");
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<size_t> frame_selection(size_t states, int every, int frames) {
  std::vector<size_t> k;
  if (states == 0) return k;
  if (every > 0) {
    for (size_t i = 0; i < states; i += static_cast<size_t>(every)) k.push_back(i);
  } else {
    const size_t n = std::min(states, static_cast<size_t>(std::max(frames, 2)));
    for (size_t i = 0; i < n; ++i) k.push_back(n == 1 ? 0 : (i * (states - 1) + (n - 1) / 2) / (n - 1));
  }
  if (k.back() != states - 1) k.push_back(states - 1);
  k.erase(std::unique(k.begin(), k.end()), k.end());
  return k;
}

render::SnapshotOptions frame_options(const OutputOptions& o, const SceneInstance& sc,
                                      const std::vector<render::Frame>& frames) {
  render::SnapshotOptions so;
  so.width = o.width;
  so.height = o.height;
  so.bounds = render::frames_bounds(frames);
  so.view = o.png_view;
  so.azimuth = o.png_azimuth;
  so.elevation = o.png_elevation;
  so.crease_colors = o.png_creases;
  so.antialias = false;  // half the time of a frame (docs/outputs.md, "Speed")
  // Nodes help on small models; on a large sheet they hide the panels.
  so.show_nodes = sc.model.num_nodes() <= kMaxNodesDrawn;
  if (o.png_ghost) {
    so.ghost = Eigen::MatrixXd::Zero(sc.model.num_nodes(), 3);
    for (int i = 0; i < sc.model.num_nodes(); ++i)
      for (int c = 0; c < sc.model.dim; ++c) so.ghost(i, c) = sc.model.X0[i * sc.model.dim + c];
  }
  if (o.png_color_by != "none" && !frames.empty()) {
    for (const auto& f : frame_fields())
      if (f.name == o.png_color_by) so.color.label = f.label;
    so.color.field = o.png_color_by;
    const auto r = render::field_range(frames, so.color.field);
    so.color.min = r[0];
    so.color.max = r[1];
  }
  return so;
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

/// frames_<tag>/<tag>_NNNN.png: the states frame_selection() picks, in one render session
/// per design.
class PngFramesWriter : public OutputWriter {
 public:
  explicit PngFramesWriter(std::shared_ptr<RenderSession> s) : session_(std::move(s)) {}
  const char* name() const override { return "png"; }
  void write(const RunResults& run, OutputFiles& out) override {
    if (run.designs().empty() || !session_->available(out)) return;
    const Workflow& w = *run.workflow;
    for (const DesignOutput& d : run.designs()) {
      const auto frames = frames_of(*d.scene, *d.path);
      if (frames.empty()) continue;
      render::SnapshotOptions so = frame_options(w.output, *d.scene, frames);
      const std::string field = so.color.field;  // a pattern without panels has no panel field
      const render::Frame& f0 = frames[0];
      if (!field.empty() && !f0.point_data.count(field) && !f0.line_data.count(field) &&
          !f0.polygon_data.count(field)) {
        out.warn("output.png.color_by: " + d.tag + " has no field '" + field +
                 "' (no panels or hinges): frames drawn plain");
        so.color = {};
      }
      const std::vector<size_t> pick = frame_selection(frames.size(), w.output.png_every, w.output.png_frames);
      const std::string dir = out.path("frames_" + d.tag);
      make_dirs(dir);
      so.title = " ";  // reserves the title band; each frame sets its own
      const bool profile = w.output.png_profile;
      if (profile) {
        so.profile.series = energy_profile_series(d, run);
        render::Series marker;
        marker.name = "this frame";
        marker.style = "points";
        marker.marker = "circle";
        marker.marker_size = 14;
        marker.color = {0.9, 0.1, 0.1};
        marker.x = {run.axis.at(d.path->states[pick[0]])};
        marker.y = {d.path->states[pick[0]].energy.total()};
        so.profile.series.push_back(marker);
        so.profile.plot.title = "Energy profile";
        so.profile.plot.xlabel = run.axis.short_label();
        so.profile.plot.ylabel = "stored energy";
      }
      render::SequenceRenderer seq(frames[pick[0]], so);
      for (size_t k : pick) {
        char name[64];
        std::snprintf(name, sizeof(name), "/%s_%04zu.png", d.tag.c_str(), k);
        const PathState& s = d.path->states[k];
        std::ostringstream title;
        title << w.name << " (" << d.tag << "): " << run.axis.short_label() << " " << run.axis.at(s) << ", energy "
              << s.energy.total() << (s.stable ? "" : "  [unstable]");
        seq.render(frames[k], dir + name, title.str(), {run.axis.at(s), s.energy.total()});
        out.add(dir + name);
        out.log().progress("rendering " + d.tag + " frame " + std::to_string(k + 1) + "/" +
                           std::to_string(frames.size()));
      }
      out.log().end_progress();
      const render::RenderTiming& t = seq.timing();
      std::ostringstream msg;
      msg.precision(3);
      msg << "rendered " << t.frames << " frames of " << d.tag << " in " << (t.update + t.gl + t.encode + t.write)
          << " s (GL " << t.gl << " s, PNG encoding " << t.encode << " s, writing " << t.write << " s)";
      out.log().info(msg.str());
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
  if (options.animation) writers.push_back(make_animation_writer());
}

}  // namespace oristudio::studio
