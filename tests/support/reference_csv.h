#pragma once
// Reads MERLIN's reference tables (tests/data/merlin/*.csv) for the tests.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace oristudio::test {

/// Numeric rows of tests/data/merlin/<name> ('#' comment lines and the column-name line skipped).
inline std::vector<std::vector<double>> read_csv(const std::string& name) {
  const std::string path = std::string(ORISTUDIO_REFERENCE_DIR) + "/merlin/" + name;
  std::ifstream in(path);
  REQUIRE(in.good());
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace oristudio::test
