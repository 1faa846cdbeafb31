// SequenceRenderer: one session for many frames, crease colours, colour maps with a colour bar,
// the ghost, back faces and the named views, each checked by its pixels.
#include <catch2/catch.hpp>

#include "test_util.h"

using namespace oristudio::render;
using rtest::folded_sheet;

namespace {

// Crease kinds for folded_sheet(n): the fold line x = n/2 a valley, the other vertical lines
// mountains, the border black, the rest (horizontal lines, diagonals) flat.
std::vector<LineKind> kinds_of(const Frame& flat, int n) {
  std::vector<LineKind> k;
  for (const auto& l : flat.lines) {
    const Eigen::RowVector3d a = flat.points.row(l[0]), b = flat.points.row(l[1]);
    const bool vertical = a.x() == b.x() && a.y() != b.y();
    const bool border = (vertical && (a.x() == 0 || a.x() == n)) || (a.y() == b.y() && (a.y() == 0 || a.y() == n));
    k.push_back(border                         ? LineKind::Boundary
                : vertical && a.x() == n / 2.0 ? LineKind::Valley
                : vertical                     ? LineKind::Mountain
                                               : LineKind::Flat);
  }
  return k;
}

size_t count_color(const rtest::PngStats& s, int r, int g, int b, int tol, int x0 = 0, int x1 = -1) {
  size_t k = 0;
  if (x1 < 0) x1 = s.width;
  for (int y = 0; y < s.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = &s.rgb[(static_cast<size_t>(y) * s.width + x) * 3];
      k += std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
    }
  return k;
}

}  // namespace

TEST_CASE("a sequence renders its frames in one session, with crease colours", "[render][sequence]") {
  DisplayGuard guard;
  INFO(guard.message());
  REQUIRE(guard.available());
  rtest::ScratchDir dir;
  const int n = 4;
  std::vector<Frame> frames;
  for (int k = 0; k < 3; ++k) frames.push_back(folded_sheet(n, 0.5 * k, k));
  for (auto& f : frames) f.line_kinds = kinds_of(frames[0], n);
  SnapshotOptions o;
  o.width = 400;
  o.height = 300;
  o.bounds = frames_bounds(frames);
  o.title = "sequence";
  o.show_nodes = false;
  o.crease_colors = true;
  o.view = "top";  // unlit, so the crease colours are exact
  SequenceRenderer seq(frames[0], o);
  for (int k = 0; k < 3; ++k)
    seq.render(frames[k], dir / ("f" + std::to_string(k) + ".png"), "frame " + std::to_string(k));
  CHECK(seq.timing().frames == 3);
  CHECK(seq.timing().gl > 0);
  CHECK(seq.timing().encode > 0);
  CHECK(dir.temp_files() == 0);
  rtest::keep_for_looking(dir / "f0.png", "sequence_creases.png");

  const auto s0 = rtest::png_stats(dir / "f0.png"), s2 = rtest::png_stats(dir / "f2.png");
  CHECK(s0.width == 400);
  CHECK(s0.height == 300);
  CHECK(count_color(s0, 214, 39, 40, 30) > 300);    // mountain red
  CHECK(count_color(s0, 31, 95, 214, 30) > 100);    // valley blue
  CHECK(count_color(s0, 150, 150, 150, 20) > 300);  // flat grey
  CHECK(count_color(s0, 0, 0, 0, 25) > 300);        // boundary black (and the title)
  CHECK(s0.bluish > 20000);                         // the panels
  CHECK(s0.rgb != s2.rgb);                          // the points moved
  // Folded by 1 rad, the right half is foreshortened in the top view: fewer panel pixels.
  CHECK(s2.bluish < 0.9 * s0.bluish);

  // A frame of another structure is refused.
  CHECK_THROWS_WITH(seq.render(folded_sheet(2, 0), dir / "bad.png"), Catch::Contains("nodes"));
  CHECK_FALSE(rtest::file_exists(dir / "bad.png"));
}

TEST_CASE("colour maps have a fixed range and a colour bar, and the ghost, back faces and views",
          "[render][sequence]") {
  DisplayGuard guard;
  INFO(guard.message());
  REQUIRE(guard.available());
  rtest::ScratchDir dir;
  const int n = 4;
  std::vector<Frame> frames{folded_sheet(n, 0.0), folded_sheet(n, 1.0)};
  for (auto& f : frames) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(f.polygons.size()));
    for (Eigen::Index p = 0; p < v.size(); ++p) v[p] = static_cast<double>(p) * (1 + f.time);
    f.polygon_data["energy density"] = v;
  }
  SnapshotOptions o;
  o.width = 480;
  o.height = 320;
  o.bounds = frames_bounds(frames);
  o.view = "top";
  o.show_nodes = false;
  o.color.field = "energy density";
  o.color.label = "energy density (J/m^2)";
  const auto r = field_range(frames, "energy density");
  CHECK(r[0] == 0);
  CHECK(r[1] == Approx(frames[0].polygons.size() - 1.0));
  o.color.min = r[0];
  o.color.max = 2 * r[1];  // the lower half of the range only: no yellow panel
  render_snapshot(frames[0], o, dir / "map.png");
  rtest::keep_for_looking(dir / "map.png", "sequence_colormap.png");
  const auto s = rtest::png_stats(dir / "map.png");
  const int bar_x0 = static_cast<int>(0.82 * s.width);
  // Viridis' dark purple end on a panel and in the bar; its yellow end only in the bar.
  CHECK(count_color(s, 68, 1, 84, 25, 0, bar_x0) > 200);
  CHECK(count_color(s, 253, 231, 37, 30, 0, bar_x0) == 0);
  CHECK(count_color(s, 253, 231, 37, 30, bar_x0) > 30);
  CHECK(count_color(s, 33, 145, 140, 40, bar_x0) > 30);  // the bar's middle, teal
  CHECK(s.bluish < 2000);                                // no plain light-blue panels left

  // An unknown field is refused by name.
  SnapshotOptions bad = o;
  bad.color.field = "nope";
  CHECK_THROWS_WITH(render_snapshot(frames[0], bad, dir / "bad.png"), Catch::Contains("nope"));

  // The ghost: the flat sheet behind the folded one, in light grey where the fold moved away.
  SnapshotOptions g;
  g.width = 400;
  g.height = 300;
  g.bounds = o.bounds;
  g.view = "top";
  g.show_nodes = false;
  g.ghost = frames[0].points;
  render_snapshot(frames[1], g, dir / "ghost.png");
  rtest::keep_for_looking(dir / "ghost.png", "sequence_ghost.png");
  CHECK(count_color(rtest::png_stats(dir / "ghost.png"), 184, 184, 184, 12) > 100);

  // From below, the opaque panels show their back face (sand); from the front and at given
  // angles the folded sheet is drawn, and an unknown view is refused.
  g.ghost.resize(0, 3);
  g.view = "angles";
  g.azimuth = 30;
  g.elevation = -60;
  render_snapshot(frames[1], g, dir / "below.png");
  rtest::keep_for_looking(dir / "below.png", "sequence_below.png");
  const auto below = rtest::png_stats(dir / "below.png");
  CHECK(count_color(below, 237, 204, 153, 40) > 5000);
  g.view = "front";
  render_snapshot(frames[1], g, dir / "front.png");
  // Seen along y, both halves of the sheet are edge-on: two lines, at an angle.
  const auto front = rtest::png_stats(dir / "front.png");
  CHECK(front.dark > 300);
  CHECK(front.bluish < 0.1 * below.non_background);
  g.view = "sideways";
  CHECK_THROWS_WITH(render_snapshot(frames[1], g, dir / "x.png"), Catch::Contains("sideways"));
}

TEST_CASE("a long frame title is shrunk to the shape's width, short of the profile beside it", "[render][sequence]") {
  DisplayGuard guard;
  INFO(guard.message());
  REQUIRE(guard.available());
  rtest::ScratchDir dir;
  const Frame f = folded_sheet(2, 0.3);
  SnapshotOptions o;
  o.width = 800;
  o.height = 400;
  o.title = " ";
  o.view = "top";
  Series curve, marker;
  curve.x = {0, 1};
  curve.y = {0, 1};
  marker.x = {0.5};
  marker.y = {0.5};
  marker.style = "points";
  o.profile.series = {curve, marker};
  o.profile.fraction = 0.5;
  SequenceRenderer seq(f, o);
  const std::string long_title =
      "kresling-bistability-map (design 12 of 36): top z -1.2999999999999998, energy 0.0123456789012345";
  seq.render(f, dir / "long.png", long_title, {0.5, 0.5});
  rtest::keep_for_looking(dir / "long.png", "sequence_long_title.png");
  const auto s = rtest::png_stats(dir / "long.png");
  // Dark title pixels in the top band: present at the left, none in the last 10 pixels before
  // the profile (x = 390..400) nor over the profile's half (the chart's own title is lower).
  const auto dark_in = [&](int x0, int x1, int rows) {
    size_t k = 0;
    for (int y = 0; y < rows; ++y)
      for (int x = x0; x < x1; ++x) {
        const unsigned char* p = &s.rgb[(static_cast<size_t>(y) * s.width + x) * 3];
        k += p[0] < 160 && p[1] < 160 && p[2] < 160;  // small anti-aliased text is grey
      }
    return k;
  };
  CHECK(dark_in(0, 200, 30) > 100);
  CHECK(dark_in(390, 400, 30) == 0);
}
