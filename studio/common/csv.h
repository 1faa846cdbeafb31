#pragma once
// CSV tables built in memory; written through OutputFiles (atomically).
#include <optional>
#include <string>
#include <vector>

namespace oristudio::studio {

/// A CSV cell: a number, or no value (written as an empty cell).
using Cell = std::optional<double>;

/// A CSV table: a header line and rows of numbers or text.
class CsvTable {
 public:
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}
  /// A row of numbers (%.17g, which reads back to the same double). Throws NonFiniteResult
  /// (finite.h) naming the column and the row for a number that is not finite.
  void add(const std::vector<Cell>& row);
  /// A row of text cells (numbers already formatted with number_text()).
  void add_text(const std::vector<std::string>& row);
  std::string str() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::string> rows_;
};

}  // namespace oristudio::studio
