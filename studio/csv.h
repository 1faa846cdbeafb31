#pragma once
// CSV tables built in memory; written through OutputFiles (atomically).
#include <string>
#include <vector>

namespace oristudio::studio {

/// A CSV table: a header line and rows of numbers or text.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add(const std::vector<double>& row);
  void add_text(const std::vector<std::string>& row);
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::string> rows_;
};

/// A number as CSV and summary text: %.17g, which reads back to the same double.
std::string fmt_double(double v);

}  // namespace oristudio::studio
