// The PNG frames and animations of a run (docs/outputs.md): a Miura sheet's frames show the
// crease colours and the colour bar of the chosen field, the default frame count, GIF and MP4
// read back by ffprobe, and the error that names ffmpeg when it is not on PATH.
#ifdef ORISTUDIO_HAVE_RENDER
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>

#include "support/cli_util.h"
#include "support/png_pixels.h"

using namespace clitest;

namespace {

std::vector<std::string> pngs_in(const fs::path& dir) {
  std::vector<std::string> f;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".png") f.push_back(e.path().filename().string());
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

TEST_CASE("frames: crease colours, a colour bar, the default count, GIF and MP4 read back",
          "[cli][render][animation]") {
  REQUIRE(have_ffmpeg());  // a dependency (scripts/setup-deps.sh)
  const fs::path dir = scratch("frames-animation");
  const fs::path out = dir / "out";
  // MERLIN's Miura folding (5 x 5 cells, 21 states) at the default frame count.
  REQUIRE(run({"run", workflow("merlin-folding.yaml").string(), "-o", out.string(), "-q", "--set", "output.vtu=false",
               "--set", "output.plots=false", "--set",
               "output.png={width: 320, height: 240, frames: 6, color_by: strain_energy_density}", "--set",
               "output.animation={format: both, fps: 4, width: 160}"},
              dir) == 0);
  const auto frames = pngs_in(out / "frames_initial");
  CHECK(frames == std::vector<std::string>{"initial_0000.png", "initial_0004.png", "initial_0008.png",
                                           "initial_0012.png", "initial_0016.png", "initial_0020.png"});
  const Pixels last = pixels(out / "frames_initial" / frames.back());
  CHECK(last.width == 320);
  CHECK(last.height == 240);
  CHECK(last.count(214, 39, 40, 40, 0, 0.8) > 50);  // mountain creases, red
  CHECK(last.count(31, 95, 214, 40, 0, 0.8) > 50);  // valley creases, blue
  // The colour bar at the right: viridis from dark purple to yellow.
  CHECK(last.count(68, 1, 84, 30, 0.8) > 10);
  CHECK(last.count(253, 231, 37, 35, 0.8) > 10);

  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  const auto& files = summary.at("files");
  for (const char* f : {"animation_initial.gif", "animation_initial.mp4"}) {
    INFO(f);
    CHECK(std::find(files.begin(), files.end(), f) != files.end());
    const auto p = probe(out / f);
    CHECK(p.at("width") == "160");
    CHECK(p.at("height") == "120");
    CHECK(p.at("nb_read_frames") == "6");
  }
  CHECK(probe(out / "animation_initial.gif").at("codec_name") == "gif");
  CHECK(probe(out / "animation_initial.mp4").at("codec_name") == "h264");
  CHECK(summary.at("settings").at("output.animation.fps") == 4.0);
}

TEST_CASE("animation: without ffmpeg on PATH the run says what is missing and keeps the rest",
          "[cli][render][animation]") {
  const fs::path dir = scratch("no-ffmpeg");
  const fs::path out = dir / "out";
  // A PATH with Xvfb (for the frames) and nothing else.
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  const char* xvfb = "/usr/bin/Xvfb";
  REQUIRE(fs::exists(xvfb));
  fs::create_symlink(xvfb, bin / "Xvfb");
  const std::string old = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", bin.c_str(), 1);
  const int rc = run({"run", workflow("merlin-folding.yaml").string(), "-o", out.string(), "-q", "--set",
                      "output.vtu=false", "--set", "output.plots=false", "--set",
                      "output.png={width: 160, height: 120, frames: 2}", "--set", "output.animation=true"},
                     dir);
  ::setenv("PATH", old.c_str(), 1);
  CHECK(rc == 4);  // an output could not be written
  const std::string err = slurp(dir / "child.stderr");
  CHECK_THAT(err, Catch::Contains("'ffmpeg' is not on PATH") && Catch::Contains("apt-get install ffmpeg"));
  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  CHECK(summary.at("warnings").dump().find("ffmpeg") != std::string::npos);
  CHECK(pngs_in(out / "frames_initial").size() == 2);
  CHECK_FALSE(fs::exists(out / "animation_initial.gif"));
}
#endif
