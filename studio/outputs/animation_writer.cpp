// animation_<tag>.gif / .mp4: each design's PNG frames (frames_<tag>/) made into an animation by
// the ffmpeg program (Debian's ffmpeg package; VTK 9.1's own movie writers do not write H.264 or
// palette-optimised GIFs). Compiled with the render layer.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "outputs/render_writers.h"

namespace oristudio::studio {

namespace {

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `command` through /bin/sh; returns its exit status and its output (both streams).
int run_command(const std::string& command, std::string* output) {
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("cannot start " + command);
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) output->append(buf, n);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

class AnimationWriter : public OutputWriter {
 public:
  const char* name() const override { return "animation"; }

  void write(const RunResults& run, OutputFiles& out) override {
    const OutputOptions& o = run.workflow->output;
    if (run.designs().empty()) return;
    if (!o.png)
      throw std::runtime_error(
          "output.animation is made from the PNG frames: set output.png: true (or animation: false)");
    const std::string ffmpeg = render::find_on_path("ffmpeg");
    if (ffmpeg.empty()) {
      const char* path = std::getenv("PATH");
      throw std::runtime_error(std::string("no GIF/MP4 written: the program 'ffmpeg' is not on PATH (") +
                               (path ? path : "unset") +
                               "); install it (Debian: apt-get install ffmpeg, scripts/setup-deps.sh) or set "
                               "output.animation: false");
    }
    for (const DesignOutput& d : run.designs()) {
      std::vector<std::string> frames;
      const std::string prefix = "frames_" + d.tag + "/";
      for (const auto& f : out.files())
        if (f.rfind(prefix, 0) == 0 && f.size() > 4 && f.compare(f.size() - 4, 4, ".png") == 0) frames.push_back(f);
      if (frames.empty()) continue;  // the PNG writer said why (no display)
      std::sort(frames.begin(), frames.end());
      if (o.animation_format != "mp4") encode(ffmpeg, frames, d.tag, "gif", o, out);
      if (o.animation_format != "gif") encode(ffmpeg, frames, d.tag, "mp4", o, out);
    }
  }

 private:
  // ffmpeg reads a numbered sequence: the frames are linked as NNNNNN.png into a scratch folder
  // (they are numbered by increment, with gaps), and the result is renamed into place.
  static void encode(const std::string& ffmpeg, const std::vector<std::string>& frames, const std::string& tag,
                     const std::string& format, const OutputOptions& o, OutputFiles& out) {
    const std::string rel = "animation_" + tag + "." + format;
    std::string scratch = out.path(".animation-XXXXXX");
    if (!::mkdtemp(scratch.data())) throw std::runtime_error("cannot make a scratch folder for " + rel);
    std::vector<std::string> links;
    auto cleanup = [&] {
      for (const auto& l : links) ::unlink(l.c_str());
      ::rmdir(scratch.c_str());
    };
    for (size_t k = 0; k < frames.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof(name), "/%06zu.png", k);
      links.push_back(scratch + name);
      if (::symlink(out.path(frames[k]).c_str(), links.back().c_str()) != 0) {
        cleanup();
        throw std::runtime_error("cannot link the frames of " + rel);
      }
    }
    int width = o.animation_width > 0 ? o.animation_width : o.width;
    std::ostringstream cmd;
    cmd << shell_quoted(ffmpeg) << " -nostdin -v error -y -framerate " << o.animation_fps << " -i "
        << shell_quoted(scratch + "/%06d.png");
    if (format == "gif") {
      // One palette for the whole animation, made from its frames.
      cmd << " -vf "
          << shell_quoted("scale=" + std::to_string(width) +
                          ":-1:flags=lanczos,split[a][b];[a]palettegen=stats_mode=full[p];[b][p]"
                          "paletteuse=dither=bayer:bayer_scale=4")
          << " -loop 0 -f gif";
    } else {
      width += width % 2;  // yuv420p needs even dimensions (-2: the height too)
      cmd << " -vf " << shell_quoted("scale=" + std::to_string(width) + ":-2:flags=lanczos")
          << " -c:v libx264 -pix_fmt yuv420p -crf 20 -movflags +faststart -f mp4";
    }
    const std::string tmp = scratch + "/out." + format;
    cmd << " " << shell_quoted(tmp);
    std::string log;
    const int rc = run_command(cmd.str(), &log);
    if (rc != 0 || ::access(tmp.c_str(), R_OK) != 0) {
      ::unlink(tmp.c_str());
      cleanup();
      throw std::runtime_error("ffmpeg failed to write " + rel + " (exit " + std::to_string(rc) + "): " + log);
    }
    if (std::rename(tmp.c_str(), out.path(rel).c_str()) != 0) {
      ::unlink(tmp.c_str());
      cleanup();
      throw std::runtime_error("cannot write " + out.path(rel));
    }
    cleanup();
    out.add(rel);
  }
};

}  // namespace

std::unique_ptr<OutputWriter> make_animation_writer() { return std::make_unique<AnimationWriter>(); }

}  // namespace oristudio::studio
