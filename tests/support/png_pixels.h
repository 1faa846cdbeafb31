#pragma once
// PNG pixels and video streams for the CLI tests, read through Debian's ffmpeg and ffprobe (the
// studio tests do not link VTK): what a picture shows, checked by its colours.
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include "support/cli_util.h"

namespace clitest {

inline std::string output_of(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

inline bool have_ffmpeg() {
  return std::system("command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1") == 0;
}

// "key=value" lines of ffprobe about the first video stream.
inline std::map<std::string, std::string> probe(const fs::path& f) {
  const std::string s = output_of(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of default=nw=1 '" +
      f.string() + "'");
  std::map<std::string, std::string> m;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line))
    if (auto eq = line.find('='); eq != std::string::npos) m[line.substr(0, eq)] = line.substr(eq + 1);
  return m;
}

// A PNG's pixels, decoded by ffmpeg (the studio tests do not link VTK).
struct Pixels {
  int width = 0, height = 0;
  std::string rgb;
  size_t count(int r, int g, int b, int tol, double x0 = 0, double x1 = 1) const {
    size_t k = 0;
    for (int y = 0; y < height; ++y)
      for (int x = static_cast<int>(x0 * width); x < static_cast<int>(x1 * width); ++x) {
        const auto* p = reinterpret_cast<const unsigned char*>(&rgb[(static_cast<size_t>(y) * width + x) * 3]);
        k += std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
      }
    return k;
  }
};

inline Pixels pixels(const fs::path& png) {
  const auto p = probe(png);
  Pixels px;
  px.width = std::stoi(p.at("width"));
  px.height = std::stoi(p.at("height"));
  px.rgb = output_of("ffmpeg -v error -i '" + png.string() + "' -f rawvideo -pix_fmt rgb24 -");
  REQUIRE(px.rgb.size() == static_cast<size_t>(px.width) * px.height * 3);
  return px;
}

}  // namespace clitest
