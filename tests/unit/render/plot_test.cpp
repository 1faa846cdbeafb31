#include <catch2/catch.hpp>
#include <cmath>

#include "test_util.h"

using namespace oristudio::render;

namespace {

void require_display(const DisplayGuard& g) {
  INFO(g.message());
  REQUIRE(g.available());
}

std::vector<Series> energy_curves() {
  Series a, b;
  a.name = "stretching";
  b.name = "bending";
  for (int i = 0; i <= 40; ++i) {
    const double u = i / 40.0;
    a.x.push_back(u);
    a.y.push_back(2.0 * u * u);
    b.x.push_back(u);
    b.y.push_back(0.3 * u + 0.2 * std::sin(6 * u));
  }
  b.style = "dashed";
  return {a, b};
}

}  // namespace

TEST_CASE("render_plot draws two series with distinct colours", "[render][plot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  PlotOptions o;
  o.width = 800;
  o.height = 600;
  o.title = "Energy vs displacement";
  o.xlabel = "displacement u";
  o.ylabel = "energy E";
  const std::string png = dir / "energy.png";
  render_plot(energy_curves(), o, png);
  rtest::keep_for_looking(png, "plot_energy.png");
  CHECK(dir.temp_files() == 0);

  const auto s = rtest::png_stats(png);
  CHECK(s.width == 800);
  CHECK(s.height == 600);
  CHECK(s.non_background > 5000);
  CHECK(s.distinct > 10);
  CHECK(s.dark > 1000);  // axes, tick labels, titles
  // Both automatic palette colours are on screen (Tableau blue and orange).
  CHECK(s.has_color(31, 119, 180, 40, 300));
  CHECK(s.has_color(255, 127, 14, 40, 150));
}

TEST_CASE("render_plot handles log y, markers, explicit colours and odd sizes", "[render][plot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  Series conv;
  conv.name = "residual";
  conv.style = "points";
  conv.color = {0.0, 0.6, 0.0};
  Series ref;
  ref.name = "slope 2";
  for (int i = 0; i < 12; ++i) {
    conv.x.push_back(i);
    conv.y.push_back(std::pow(10.0, -i));
    ref.x.push_back(i);
    ref.y.push_back(std::pow(10.0, -0.5 * i));
  }
  conv.y[3] = 0;  // dropped on a log axis rather than breaking it
  PlotOptions o;
  o.width = 517;
  o.height = 333;
  o.log_y = true;
  o.title = "Newton convergence";
  o.xlabel = "iteration";
  o.ylabel = "|r|";
  const std::string png = dir / "conv.png";
  render_plot({conv, ref}, o, png);
  rtest::keep_for_looking(png, "plot_log.png");
  const auto s = rtest::png_stats(png);
  CHECK(s.width == 517);
  CHECK(s.height == 333);
  CHECK(s.has_color(0, 153, 0, 40, 50));  // the green markers
  CHECK(s.dark > 300);
}

TEST_CASE("render_plot rejects malformed series", "[render][plot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  Series s;
  s.name = "ragged";
  s.x = {0, 1, 2};
  s.y = {0, 1};
  CHECK_THROWS_WITH(render_plot({s}, {}, dir / "p.png"), Catch::Contains("ragged"));
  s.y = {0, 1, 2};
  s.style = "wiggly";
  CHECK_THROWS_WITH(render_plot({s}, {}, dir / "p.png"), Catch::Contains("wiggly"));
  CHECK(dir.files().empty());
}

TEST_CASE("render_plot draws a one-point line series as a marker, on a readable axis", "[render][plot]") {
  // A staged run with a single stage plots one point per design variable.
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  Series a;
  a.name = "node4.x";
  a.x = {0.0};
  a.y = {23.2};
  a.color = {0.8, 0.1, 0.1};
  PlotOptions o;
  o.width = 640;
  o.height = 480;
  const std::string png = dir / "one.png";
  render_plot({a}, o, png);
  rtest::keep_for_looking(png, "plot_one_point.png");
  const auto s = rtest::png_stats(png);
  // The marker is drawn in the series colour (a line through one point draws nothing).
  CHECK(s.has_color(204, 26, 26, 40, 30));
}

TEST_CASE("render_plot draws a segments series pair by pair, never joining the pairs", "[render][plot]") {
  DisplayGuard guard;
  require_display(guard);
  rtest::ScratchDir dir;
  // Two horizontal strokes; as a polyline the second point would also be joined to the third by a
  // long diagonal.
  Series s;
  s.name = "contours";
  s.color = {0.9, 0.1, 0.1};
  s.x = {0, 1, 0, 1};
  s.y = {0, 0, 1, 1};
  PlotOptions o;
  o.title = "Segments";
  s.style = "segments";
  render_plot({s}, o, dir / "segments.png");
  s.style = "line";
  render_plot({s}, o, dir / "line.png");
  rtest::keep_for_looking(dir / "segments.png", "plot_segments.png");
  const auto seg = rtest::png_stats(dir / "segments.png"), line = rtest::png_stats(dir / "line.png");
  CHECK(seg.reddish > 400);                 // both strokes drawn
  CHECK(line.reddish > seg.reddish + 300);  // the polyline's diagonal is not there
  s.x.pop_back();
  s.y.pop_back();
  s.style = "segments";
  CHECK_THROWS_WITH(render_plot({s}, o, dir / "odd.png"), Catch::Contains("odd number of points"));
}
