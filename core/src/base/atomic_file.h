#pragma once
// Atomic file output, one implementation for the whole project: the render layer (VTU, PNG) and
// the studio (CSV, summary.json) write every file through it. Readers (ParaView watching a
// folder, a script polling summary.json) must never see a half-written file, so each file goes
// to a temporary sibling, is flushed to the disk and renamed into place.
//
// Why in the core: it is the one library every other layer links (render and studio both; the
// studio also builds without render), and it is plain POSIX, no VTK, YAML or CLI. It is not part
// of the plugin API (plugin.h does not include it).
#include <string>

namespace oristudio {

/// "<path>.tmp-<pid>": a sibling of `path`, so that rename() stays within one file system.
std::string atomic_temp_path(const std::string& path);

/// Writes `bytes` to atomic_temp_path(path), fsyncs it, and renames it to `path` (replacing any
/// file there). On any failure the temporary file is removed and std::runtime_error names `path`
/// and the step that failed ("cannot write '<path>': rename failed: <reason>").
void write_file_atomic(const std::string& path, const std::string& bytes);

/// mkdir -p: creates `dir` and its missing parents (mode 0755). Throws std::runtime_error naming
/// the folder that could not be created.
void make_dirs(const std::string& dir);

}  // namespace oristudio
