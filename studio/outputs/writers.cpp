// The registry of output writers, and the output folder as the writers see it.
#include <algorithm>
#include <cstdio>

#include "base/atomic_file.h"

#include "outputs/outputs.h"

namespace oristudio::studio {

std::vector<DesignOutput> RunResults::designs() const {
  std::vector<DesignOutput> d;
  if (!initial.path.states.empty()) d.push_back({"initial", &initial.scene, &initial.path});
  if (have_optimal) d.push_back({"optimal", &optimal.scene, &optimal.path});
  return d;
}

void OutputFiles::write(const std::string& rel, const std::string& content) {
  const std::string p = path(rel);
  make_dirs(p.substr(0, p.rfind('/')));
  write_file_atomic(p, content);
  add(rel);
}

void OutputFiles::add(const std::string& file) {
  const std::string rel = file.compare(0, dir_.size() + 1, dir_ + "/") == 0 ? file.substr(dir_.size() + 1) : file;
  for (const auto& f : files_)
    if (f == rel) return;  // a file rewritten during the run (stages.csv) is listed once
  files_.push_back(rel);
}

void OutputFiles::remove(const std::string& rel) {
  std::remove(path(rel).c_str());
  files_.erase(std::remove(files_.begin(), files_.end(), rel), files_.end());
}

void OutputFiles::warn(const std::string& m) {
  warnings_.push_back(m);
  log_.warn(m);
}

Writers make_writers(const OutputOptions& options, OutputFiles& out) {
  Writers w;
  if (options.csv) w.push_back(make_csv_writer());
  if (options.fold || options.obj || options.stl) w.push_back(make_export_writer());
    // The one place that knows whether the render layer was built.
#ifdef ORISTUDIO_HAVE_RENDER
  add_render_writers(options, w);
#else
  if (options.vtu || options.png || options.plots || options.animation)
    out.warn("built without the render layer: no VTU, PNG or animation output");
#endif
  (void)out;
  return w;
}

}  // namespace oristudio::studio
