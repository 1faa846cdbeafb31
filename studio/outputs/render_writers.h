#pragma once
// Shared by the writers backed by the render layer (compiled only when it is built).
#include <memory>

#include <oristudio/render/render.h>

#include "outputs/outputs.h"

namespace oristudio::studio {

/// The display the PNG writers render on: a private Xvfb started when the first image is drawn
/// (render::DisplayGuard), stopped when the writers are done. Without one, a warning says so and
/// every other output is still written.
class RenderSession {
 public:
  /// True when images can be drawn; the first call starts the display (and warns if it cannot).
  bool available(OutputFiles& out);

 private:
  std::unique_ptr<render::DisplayGuard> display_;
};

/// The deformation frames of a path (one per state): deformed nodes, bars with their strain,
/// panels, the displacement field; time = the state's displacement.
std::vector<render::Frame> frames_of(const SceneInstance& scene, const PathResult& path);

/// A field the frames can be coloured by (output.png.color_by): its name (the frame's key) and
/// the colour bar's title with units.
struct FrameField {
  std::string name, label;
};
/// strain_energy_density (per panel), fold_energy (per crease), bar_strain, displacement.
const std::vector<FrameField>& frame_fields();

/// Which panels each element's energy goes to (precomputed once per scene).
struct FrameFieldMaps {
  FrameFieldMaps(const Model& m, const std::vector<std::vector<int>>& polygons);
  std::vector<double> area;                      ///< per polygon, undeformed
  std::vector<std::vector<int>> bar_polygons;    ///< per bar: the polygons holding both its nodes
  std::vector<std::vector<int>> hinge_polygons;  ///< per bending hinge: the polygons holding its axis
  std::vector<int> hinge_bar;                    ///< per fold hinge: the bar on its axis (-1: none)
};

/// Adds polygon_data "strain_energy_density" (bar and bending energy per undeformed panel area)
/// and line_data "fold_energy" (the fold hinges' energy on their crease bars, 0 elsewhere) of
/// the state u to `f` (element_energies(), oristudio/element_energies.h).
void add_energy_fields(const FrameFieldMaps& maps, const Model& m, const Eigen::VectorXd& u, render::Frame& f);

/// Per bar of the scene's model: mountain, valley, boundary (an edge of one face or 'B'), flat
/// (other face edges, diagonals, centre bars); all Plain for a pattern without faces or edges.
std::vector<render::LineKind> line_kinds(const SceneInstance& scene);

/// Frames of models with more nodes than this are drawn without node markers (they would hide
/// the panels).
constexpr int kMaxNodesDrawn = 400;

/// The snapshot settings of a design's frames from the output options: fixed bounds and colour
/// range over all `frames`, view, crease colours, ghost.
render::SnapshotOptions frame_options(const OutputOptions& o, const SceneInstance& scene,
                                      const std::vector<render::Frame>& frames);

/// The states a sequence draws (indices into path.states, ascending, the last included):
/// every `every`-th when every > 0, else at most `frames` spread evenly.
std::vector<size_t> frame_selection(size_t states, int every, int frames);

/// The animation writer (animation_writer.cpp): GIF / MP4 of the PNG frames through ffmpeg.
std::unique_ptr<OutputWriter> make_animation_writer();

/// The energy profile of a design (plot_writer.cpp): the families' energies, the total solid
/// where stable and dashed where not, markers at the critical points, the branch switches and
/// the states drawn as frames.
std::vector<render::Series> energy_profile_series(const DesignOutput& d, const RunResults& run);

/// The plot writer (plot_writer.cpp): energy profiles, convergence, stage overlays, bifurcation.
std::unique_ptr<OutputWriter> make_plot_writer(std::shared_ptr<RenderSession> session);

}  // namespace oristudio::studio
