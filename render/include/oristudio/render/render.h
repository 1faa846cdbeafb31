#pragma once
// Headless output through VTK: VTU/PVD series, PNG snapshots of deformed shapes, PNG plots.
// The render layer knows VTK and nothing of YAML or the CLI; it takes plain data (below) so the
// core stays free of VTK.
#include <Eigen/Dense>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace oristudio::render {

/// One deformation frame of a bar-and-hinge structure.
struct Frame {
  Eigen::MatrixXd points;                    ///< #nodes x 3 current coordinates (z = 0 for planar)
  std::vector<std::array<int, 2>> lines;     ///< bars, as node index pairs
  std::vector<std::vector<int>> polygons;    ///< triangles / panels to shade (may be empty)
  std::map<std::string, Eigen::MatrixXd> point_data;  ///< per-node fields, #nodes x (1 or 3)
  std::map<std::string, Eigen::VectorXd> line_data;   ///< per-bar scalar fields (size = #lines)
  double time = 0;                           ///< PVD timestep value
};

/// Writes `frames` as <dir>/<stem>_<NNNN>.vtu plus <dir>/<stem>.pvd (a ParaView time series).
/// Every file is written to a temporary name and renamed. Returns the paths written (PVD last).
/// Throws std::runtime_error naming the file on failure.
std::vector<std::string> write_vtu_series(const std::vector<Frame>& frames, const std::string& dir,
                                          const std::string& stem);

struct SnapshotOptions {
  int width = 800, height = 600;
  /// Camera: "auto" picks a 2D view for planar frames (all z == 0) and an isometric view otherwise.
  /// With fixed `bounds`, "auto" decides from the bounds (zmin == zmax == 0), so a sequence that
  /// starts flat and folds keeps one camera. "2d" and "3d" force a view.
  std::string view = "auto";
  /// Fixed bounds over all frames (xmin,xmax,ymin,ymax,zmin,zmax) so the camera does not jump;
  /// empty: computed from the frames given.
  std::vector<double> bounds;
  std::string title;          ///< drawn top-left, e.g. "u = 0.75"
  bool show_nodes = true;
};

/// Renders one frame off-screen to a PNG (atomic write). Throws std::runtime_error on failure.
void render_snapshot(const Frame& frame, const SnapshotOptions& options, const std::string& png);

/// Union bounds of all frames (for SnapshotOptions::bounds).
std::vector<double> frames_bounds(const std::vector<Frame>& frames);

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::string style = "line";  ///< "line", "points", "dashed"
  std::array<double, 3> color{-1, -1, -1};  ///< RGB in [0,1]; negative: automatic palette
};

struct PlotOptions {
  int width = 800, height = 600;
  std::string title, xlabel, ylabel;
  bool log_y = false;
};

/// Renders a 2D line chart off-screen to a PNG (atomic write).
void render_plot(const std::vector<Series>& series, const PlotOptions& options,
                 const std::string& png);

/// Off-screen rendering needs an X server with Debian's VTK. When DISPLAY is unset this starts
/// a private Xvfb on a free display number and sets DISPLAY; the guard stops it on destruction.
/// `available()` is false (with `message()` saying why) when rendering is impossible, so the
/// caller can still write every non-image output.
class DisplayGuard {
 public:
  DisplayGuard();
  ~DisplayGuard();
  DisplayGuard(const DisplayGuard&) = delete;
  DisplayGuard& operator=(const DisplayGuard&) = delete;
  bool available() const { return available_; }
  const std::string& message() const { return message_; }
  bool started_xvfb() const { return pid_ > 0; }
  /// Process id of the private Xvfb, -1 when none was started.
  int xvfb_pid() const { return pid_; }

 private:
  bool available_ = false;
  std::string message_;
  int pid_ = -1;
  std::string old_display_;
  bool had_display_ = false;
};

}  // namespace oristudio::render
