#include "csv.h"

#include <cmath>
#include <cstdio>

namespace oristudio::studio {

std::string fmt_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

void CsvTable::add(const std::vector<double>& row) {
  std::string s;
  for (size_t k = 0; k < row.size(); ++k) s += (k ? "," : "") + fmt_double(row[k]);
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
