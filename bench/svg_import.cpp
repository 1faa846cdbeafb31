// Benchmark: importing large SVG crease patterns with the svg-file pattern (docs/import.md,
// "Speed"). Writes two drawings of about 10 000 straight segments into a temporary folder and
// prints the best wall time of three imports of each:
//   grid    a 58 x 58 grid of squares with one diagonal each, every edge its own segment
//           (how Origami Simulator's files and most editors draw a tessellation): 10 208 segments;
//   lines   100 long horizontal, 100 vertical lines and 10 diagonals, every crossing found by
//           the arrangement: 210 segments, ~ 11 000 crossings.
// Not a test: it prints figures.
//   build/bench/oristudio_bench_svg_import [--out DIR]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <oristudio/plugin_loader.h>

namespace {

namespace fs = std::filesystem;

std::string line(double x1, double y1, double x2, double y2, const char* stroke) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "<line x1=\"%g\" y1=\"%g\" x2=\"%g\" y2=\"%g\" stroke=\"%s\"/>\n", x1, y1, x2, y2,
                stroke);
  return buf;
}

// n x n squares of side 10; boundary black, grid lines alternately red and blue, diagonals yellow.
int write_grid(const fs::path& file, int n) {
  std::ofstream out(file);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\">\n";
  int segments = 0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < n; ++j) {
      const char* h = (i == 0 || i == n) ? "#000000" : (i % 2 ? "#ff0000" : "#0000ff");
      const char* v = (i == 0 || i == n) ? "#000000" : (i % 2 ? "#0000ff" : "#ff0000");
      out << line(10 * j, 10 * i, 10 * (j + 1), 10 * i, h) << line(10 * i, 10 * j, 10 * i, 10 * (j + 1), v);
      segments += 2;
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j, ++segments) out << line(10 * j, 10 * i, 10 * (j + 1), 10 * (i + 1), "#ffff00");
  out << "</svg>\n";
  return segments;
}

// A square outline and long creases across it that cross each other.
int write_lines(const fs::path& file, int n) {
  std::ofstream out(file);
  const double size = 10.0 * (n + 1);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\">\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << size << "\" height=\"" << size
      << "\" stroke=\"#000000\" fill=\"none\"/>\n";
  int segments = 4;
  for (int i = 1; i <= n; ++i, segments += 2)
    out << line(0, 10 * i, size, 10 * i, "#ff0000") << line(10 * i + 0.37, 0, 10 * i + 0.37, size, "#0000ff");
  for (int k = 1; k <= 10; ++k, ++segments) out << line(0, size * k / 11.0, size * k / 11.0, 0, "#ff00ff");
  out << "</svg>\n";
  return segments;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path dir = fs::temp_directory_path() / "oristudio_bench_svg_import";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--out") dir = argv[i + 1];
  fs::create_directories(dir);
  oristudio::PluginLoader loader;
  const auto& plugin = loader.get(oristudio::PluginKind::Pattern, "svg-file");
  std::printf("%-6s %9s %9s %9s %9s %10s\n", "file", "segments", "vertices", "faces", "crossings", "seconds");
  for (const std::string kind : {"grid", "lines"}) {
    const fs::path file = dir / (kind + ".svg");
    const int segments = kind == "grid" ? write_grid(file, 58) : write_lines(file, 100);
    oristudio::ParamSet p;
    p.set("file", file.string());
    std::string err;
    if (!p.complete(plugin.params, &err)) {
      std::cerr << err << "\n";
      return 1;
    }
    double best = 1e300;
    oristudio::Pattern pattern;
    for (int run = 0; run < 3; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      pattern = loader.make_pattern("svg-file", p)->generate();
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    double crossings = 0;
    for (const auto& f : pattern.report.figures)
      if (f.first == "crossings") crossings = f.second;
    std::printf("%-6s %9d %9d %9zu %9.0f %10.3f\n", kind.c_str(), segments, pattern.num_nodes(), pattern.faces.size(),
                crossings, best);
  }
  return 0;
}
