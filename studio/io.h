#pragma once
// Output helpers: atomic file writes, folders, CSV.
#include <string>
#include <vector>

namespace oristudio::studio {

/// Writes `content` to `path` through a temporary file in the same folder and rename(), so a
/// reader never sees a half-written file. Throws std::runtime_error naming the file.
void write_file_atomic(const std::string& path, const std::string& content);
/// mkdir -p. Throws std::runtime_error naming the folder.
void make_dirs(const std::string& dir);
bool path_exists(const std::string& p);

/// A CSV table built in memory and written atomically.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add(const std::vector<double>& row);
  void add_text(const std::vector<std::string>& row);
  std::string str() const;
  void write(const std::string& path) const { write_file_atomic(path, str()); }

 private:
  std::vector<std::string> header_;
  std::vector<std::string> rows_;
};

std::string fmt_double(double v);

}  // namespace oristudio::studio
