#pragma once
// Atomic file output: readers (ParaView watching a folder, a web page polling a PNG) must never
// see a half-written file, so every output goes to a temporary sibling and is renamed into place.
#include <string>

namespace oristudio::render::detail {

/// "<path>.tmp-<pid>": a sibling of `path`, so that rename() stays within one file system.
std::string temp_path(const std::string& path);

/// Writes `bytes` to temp_path(path), flushes it, and renames it to `path`.
/// On any failure the temporary file is removed and std::runtime_error names `path`.
void write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace oristudio::render::detail
