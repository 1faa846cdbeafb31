#include <vtkNew.h>
#include <vtkRenderWindow.h>

#include <catch2/catch.hpp>

#include "test_util.h"

using namespace oristudio::render;
using rtest::folded_sheet;

namespace {

void require_display(const DisplayGuard& g) {
  INFO(g.message());
  REQUIRE(g.available());
}

}  // namespace

TEST_CASE("frames_bounds is the union over frames", "[render][snapshot]") {
  const auto b = frames_bounds({folded_sheet(2, 0), folded_sheet(2, 1.2)});
  REQUIRE(b.size() == 6);
  CHECK(b[0] == 0);
  CHECK(b[1] == 2);  // the flat frame reaches x = 2
  CHECK(b[2] == 0);
  CHECK(b[3] == 2);
  CHECK(b[4] == 0);
  CHECK(b[5] == Approx(std::sin(1.2)));
  CHECK(frames_bounds({}).empty());
}

TEST_CASE("render_snapshot draws a planar frame", "[render][snapshot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  SnapshotOptions o;
  o.width = 640;
  o.height = 480;
  o.title = "u = 0.00";
  const std::string png = dir / "flat.png";
  render_snapshot(folded_sheet(3, 0), o, png);
  rtest::keep_for_looking(png, "snapshot_flat.png");
  CHECK(dir.temp_files() == 0);

  const auto s = rtest::png_stats(png);
  CHECK(s.width == 640);
  CHECK(s.height == 480);
  CHECK(s.non_background > 0.2 * 640 * 480);  // panels fill a good part of the view
  CHECK(s.distinct > 10);
  CHECK(s.dark > 2000);         // bars
  CHECK(s.bluish > 20000);      // panels
  CHECK(s.reddish > 100);       // nodes
  CHECK(s.top_left_dark > 30);  // the title
}

TEST_CASE("render_snapshot draws a folded 3D frame at the exact size", "[render][snapshot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  const std::vector<Frame> frames{folded_sheet(4, 0), folded_sheet(4, 1.1)};
  SnapshotOptions o;
  o.width = 900;
  o.height = 500;
  o.bounds = frames_bounds(frames);
  o.title = "fold = 1.1 rad";
  o.view = "3d";
  const std::string png = dir / "fold.png";
  render_snapshot(frames[1], o, png);
  rtest::keep_for_looking(png, "snapshot_fold.png");

  const auto s = rtest::png_stats(png);
  CHECK(s.width == 900);
  CHECK(s.height == 500);
  CHECK(s.non_background > 0.05 * 900 * 500);
  CHECK(s.distinct > 50);  // shading gives many tones
  CHECK(s.dark > 2000);
  CHECK(s.bluish > 10000);
  CHECK(s.reddish > 100);

  // "auto" must pick the 3D view from fixed bounds with depth even for the flat first frame,
  // and without nodes there are no red pixels.
  o.view = "auto";
  o.show_nodes = false;
  render_snapshot(frames[0], o, png);
  const auto flat = rtest::png_stats(png);
  CHECK(flat.reddish == 0);
  CHECK(flat.bluish > 10000);
}

TEST_CASE("render_snapshot keeps the exact size beyond the Xvfb screen", "[render][snapshot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  SnapshotOptions o;
  o.width = 2200;  // the private Xvfb screen is 1920 x 1080
  o.height = 1300;
  const std::string png = dir / "big.png";
  render_snapshot(folded_sheet(2, 0.6), o, png);
  const auto s = rtest::png_stats(png);
  CHECK(s.width == 2200);
  CHECK(s.height == 1300);
  CHECK(s.dark > 5000);
}

TEST_CASE("render_snapshot rejects bad options", "[render][snapshot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  SnapshotOptions o;
  o.view = "sideways";
  CHECK_THROWS_WITH(render_snapshot(folded_sheet(1, 0), o, dir / "a.png"), Catch::Contains("sideways"));
  o = SnapshotOptions{};
  o.bounds = {0, 1};
  CHECK_THROWS_AS(render_snapshot(folded_sheet(1, 0), o, dir / "a.png"), std::runtime_error);
  o = SnapshotOptions{};
  o.width = 0;
  CHECK_THROWS_AS(render_snapshot(folded_sheet(1, 0), o, dir / "a.png"), std::runtime_error);
  CHECK(dir.files().empty());
}

TEST_CASE("rendering without any display throws instead of aborting", "[render][snapshot]") {
  vtkNew<vtkRenderWindow> probe;
  const bool x_build = std::string(probe->GetClassName()).find("XOpenGL") != std::string::npos;
  if (!x_build) {
    WARN("VTK renders without X here (" << probe->GetClassName() << "); nothing to check");
    return;
  }
  rtest::EnvOverride no_display("DISPLAY", nullptr);
  rtest::ScratchDir dir;
  CHECK_THROWS_WITH(render_snapshot(folded_sheet(1, 0), {}, dir / "a.png"), Catch::Contains("DisplayGuard"));
  CHECK_THROWS_WITH(render_plot({}, {}, dir / "b.png"), Catch::Contains("DISPLAY"));
  {
    // A DISPLAY naming a dead local server is just as fatal for VTK.
    rtest::EnvOverride dead("DISPLAY", ":189");
    CHECK_THROWS_WITH(render_snapshot(folded_sheet(1, 0), {}, dir / "a.png"), Catch::Contains("no X server answers"));
  }
  CHECK(dir.files().empty());
}
