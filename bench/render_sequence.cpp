// oristudio_bench_render: frames per second of the PNG frame writer (docs/outputs.md, "Speed").
//
// A Miura-ori sheet of n x n cells (ConfigMiura(n, n, theta, 2, 2, 15)) folded rigidly from
// theta = 80 to 20 degrees by the pattern generator itself, drawn as the studio draws a path:
// studio::frames_of() (bars with strain, panels, crease assignments, energy fields) and one
// render::SequenceRenderer per sequence, coloured by the panels' strain energy density with the
// crease colours, at 800 x 600. Prints frames/s and the share of the time spent updating the
// pipeline, in GL (render and read-back), in PNG encoding and in writing the files. Starts a
// private Xvfb when DISPLAY is unset, as oristudio does.
//
//   oristudio_bench_render [--n 10,36] [--frames 100] [--size 800x600] [--color FIELD|none]
//
// n = 10: 800 triangles (the 10 x 10 sheet of the frame-rate goal, docs/outputs.md); n = 36: 10 368 triangles.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <oristudio/plugin_loader.h>
#include "model/scene.h"

#include "miura_sheet.h"
#include "outputs/render_writers.h"

using namespace oristudio;

namespace {

struct Args {
  std::vector<int> sizes = {10, 36};
  int frames = 100, width = 800, height = 600;
  std::string color = "strain_energy_density";
};

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr,
               "%s\nusage: oristudio_bench_render [--n 10,36] [--frames 100] [--size 800x600] [--color FIELD|none]\n",
               why);
  std::exit(2);
}

// Every option takes a value: --key value pairs.
Args parse(int argc, char** argv) {
  Args a;
  if (argc % 2 == 0) usage("every option takes a value");
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], v = argv[i + 1];
    bool ok = true;
    if (key == "--n")
      ok = bench::size_list(v, &a.sizes);
    else if (key == "--frames")
      ok = (a.frames = std::atoi(v.c_str())) >= 2;
    else if (key == "--size")
      ok = std::sscanf(v.c_str(), "%dx%d", &a.width, &a.height) == 2;
    else if (key == "--color")
      a.color = v;
    else
      usage(("unknown argument " + key).c_str());
    if (!ok) usage(("bad value for " + key + ": " + v).c_str());
  }
  return a;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  render::DisplayGuard display;
  if (!display.available()) {
    std::fprintf(stderr, "no display: %s\n", display.message().c_str());
    return 1;
  }
  char tmpl[] = "/tmp/oristudio-bench-render-XXXXXX";
  if (!mkdtemp(tmpl)) return 1;
  const std::string dir = tmpl;
  PluginLoader loader;
  // Wall time counts the other processes of a loaded machine too; process CPU time (all threads,
  // llvmpipe's included) is this program's own work. The split is of wall time.
  std::printf("%5s %9s %7s %8s %8s | %6s %5s %7s %6s %8s %6s %8s\n", "n", "triangles", "frames", "render s", "frames/s",
              "update", "GL", "encode", "write", "prepare s", "cpu s", "frames/cpu s");
  for (int n : args.sizes) {
    SceneDescription d = bench::miura_sheet(n, 80.0, 2.0, 2.0, 15.0);
    bench::add_material(d, "bar", "ogden-bar", {{"E0", 1.0e6}, {"A", 0.1}});
    bench::add_material(d, "fold", "enhanced-linear-spring", {{"k", 0.1}, {"theta1", 0.1}, {"theta2", 359.9}});
    bench::add_material(d, "bend", "enhanced-linear-spring", {{"k", 1.0e4}, {"theta1", 0.1}, {"theta2", 359.9}});
    const auto t_prep = std::chrono::steady_clock::now();
    SceneBuilder builder(loader, d);
    const SceneInstance scene = builder.build();
    // The path: the generator's rigid folding states, as displacements from theta = 80.
    PathResult path;
    for (int k = 0; k < args.frames; ++k) {
      const double theta = 80.0 - 60.0 * k / (args.frames - 1);
      const Pattern p = builder.pattern({{"theta", theta}});
      PathState s;
      s.step = k;
      s.displacement = theta;
      s.u.resize(scene.model.num_dofs());
      for (int i = 0; i < p.num_nodes(); ++i)
        for (int c = 0; c < 3; ++c) s.u[3 * i + c] = p.nodes(i, c) - scene.model.X0[3 * i + c];
      path.states.push_back(s);
    }
    const auto frames = studio::frames_of(scene, path);
    studio::OutputOptions o;
    o.width = args.width;
    o.height = args.height;
    o.png_color_by = args.color;
    render::SnapshotOptions so = studio::frame_options(o, scene, frames);
    so.title = "Miura";
    const double prep = seconds_since(t_prep);

    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = bench::cpu_seconds();
    render::SequenceRenderer seq(frames[0], so);
    for (int k = 0; k < args.frames; ++k) {
      char name[64];
      std::snprintf(name, sizeof(name), "/miura_%04d.png", k);
      seq.render(frames[k], dir + name,
                 "Miura " + std::to_string(n) + " x " + std::to_string(n) + ", frame " + std::to_string(k));
    }
    const double T = seconds_since(t0), cpu = bench::cpu_seconds() - cpu0;
    const render::RenderTiming& t = seq.timing();
    const double setup = T - (t.update + t.gl + t.encode + t.write);
    std::printf(
        "%5d %9zu %7d %8.2f %8.1f | %5.0f%% %4.0f%% %6.0f%% %5.0f%% %8.2f %6.2f %8.1f   (session setup %.2f s)\n", n,
        frames[0].polygons.size(), args.frames, T, args.frames / T, 100 * t.update / T, 100 * t.gl / T,
        100 * t.encode / T, 100 * t.write / T, prep, cpu, args.frames / cpu, setup);
    std::fflush(stdout);
    for (int k = 0; k < args.frames; ++k) {
      char name[64];
      std::snprintf(name, sizeof(name), "/miura_%04d.png", k);
      std::remove((dir + name).c_str());
    }
  }
  ::rmdir(dir.c_str());
  return 0;
}
