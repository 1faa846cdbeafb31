#include "io.h"

#include <errno.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace oristudio::studio {

bool path_exists(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0;
}

void make_dirs(const std::string& dir) {
  if (dir.empty()) return;
  std::string cur;
  std::stringstream ss(dir);
  std::string part;
  if (dir[0] == '/') cur = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    cur += part + "/";
    if (mkdir(cur.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error("cannot create folder " + cur + ": " + std::strerror(errno));
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    out << content;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + path + " (disk full?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot move " + tmp + " to " + path + ": " + std::strerror(errno));
  }
}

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
