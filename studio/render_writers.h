#pragma once
// Shared by the writers backed by the render layer (compiled only when it is built).
#include <memory>

#include <oristudio/render/render.h>

#include "outputs.h"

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

/// The plot writer (plot_writer.cpp): energy profiles, convergence, stage overlays, bifurcation.
std::unique_ptr<OutputWriter> make_plot_writer(std::shared_ptr<RenderSession> session);

}  // namespace oristudio::studio
