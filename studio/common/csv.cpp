#include "common/csv.h"

#include "common/finite.h"

namespace oristudio::studio {

void CsvTable::add(const std::vector<Cell>& row) {
  std::string s;
  for (size_t k = 0; k < row.size(); ++k) {
    const std::string what =
        "column " + (k < header_.size() ? header_[k] : std::to_string(k)) + ", row " + std::to_string(rows_.size() + 1);
    s += (k ? "," : "") + number_text(row[k], what);
  }
  rows_.push_back(s);
}

void CsvTable::add_text(const std::vector<std::string>& row) {
  std::string s;
  for (size_t k = 0; k < row.size(); ++k) s += (k ? "," : "") + row[k];
  rows_.push_back(s);
}

std::string CsvTable::str() const {
  std::string s;
  for (size_t k = 0; k < header_.size(); ++k) s += (k ? "," : "") + header_[k];
  s += "\n";
  for (const auto& r : rows_) s += r + "\n";
  return s;
}

}  // namespace oristudio::studio
