#pragma once
// Reading an importer's input file safely (shared by the fold-file, svg-file and obj-file
// patterns): only a regular file (a FIFO, a device such as /dev/zero, a directory or a socket
// is refused before anything is read, so nothing can hang or exhaust memory), at most
// kMaxImportBytes, with every problem a std::invalid_argument "<file>: what is wrong".
#include <cstdint>
#include <string>

namespace oristudio::patterns {

/// The largest file an importer reads: 64 MiB (a 10 000-segment SVG is about 0.5 MiB, MERLIN2's
/// freeform OBJ 24 KiB).
constexpr std::uintmax_t kMaxImportBytes = 64ull << 20;

/// The whole content of `file` (binary).
/// Inputs: file, the path as the user gave it (used in messages); max_bytes, the size limit.
/// Throws std::invalid_argument "<file>: ..." when the file is missing, not a regular file,
/// larger than max_bytes (the limit is named) or unreadable.
std::string read_import_file(const std::string& file, std::uintmax_t max_bytes = kMaxImportBytes);

/// Line and column (1-based) of a 0-based byte offset into `text`.
std::pair<size_t, size_t> line_column(const std::string& text, size_t offset);

/// A coordinate or tolerance for a message: six significant digits ("%.6g": 1e-09, 77777100).
std::string message_number(double v);

}  // namespace oristudio::patterns
