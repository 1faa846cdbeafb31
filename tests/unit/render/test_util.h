#pragma once
// Shared fixtures for the render tests: a small folding sheet, scratch folders, PNG statistics.
#include <dirent.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "oristudio/render/render.h"

namespace rtest {

using oristudio::render::Frame;

/// A square sheet of (n x n) unit cells, each split into two triangles, folded about x = n/2 by
/// `fold` radians (0: flat). Bars are the cell edges and diagonals; "displacement" is relative to
/// the flat sheet and "strain" is a per-bar ramp.
inline Frame folded_sheet(int n, double fold, double time = 0) {
  Frame f;
  const int m = n + 1;
  f.points.resize(m * m, 3);
  Eigen::MatrixXd flat(m * m, 3);
  const double mid = n / 2.0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int k = j * m + i;
      flat.row(k) << i, j, 0;
      double x = i, z = 0;
      if (i > mid) {  // rotate the right half up about the line x = mid
        x = mid + (i - mid) * std::cos(fold);
        z = (i - mid) * std::sin(fold);
      }
      f.points.row(k) << x, j, z;
    }
  auto id = [m](int i, int j) { return j * m + i; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      if (i + 1 < m) f.lines.push_back({id(i, j), id(i + 1, j)});
      if (j + 1 < m) f.lines.push_back({id(i, j), id(i, j + 1)});
      if (i + 1 < m && j + 1 < m) {
        f.lines.push_back({id(i, j), id(i + 1, j + 1)});
        f.polygons.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        f.polygons.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  f.point_data["displacement"] = f.points - flat;
  Eigen::VectorXd strain(static_cast<Eigen::Index>(f.lines.size()));
  for (Eigen::Index b = 0; b < strain.size(); ++b) strain(b) = 0.001 * b + fold;
  f.line_data["strain"] = strain;
  f.time = time;
  return f;
}

/// A fresh folder under /tmp, removed (flat) on destruction.
struct ScratchDir {
  std::string path;
  ScratchDir() {
    char tmpl[] = "/tmp/oristudio-render-test-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~ScratchDir() {
    for (const auto& f : files()) {
      const std::string p = path + "/" + f;
      if (::unlink(p.c_str()) != 0) ::rmdir(p.c_str());
    }
    ::rmdir(path.c_str());
  }
  std::vector<std::string> files() const { return files_in(path); }
  static std::vector<std::string> files_in(const std::string& path) {
    std::vector<std::string> out;
    if (DIR* d = ::opendir(path.c_str())) {
      while (dirent* e = ::readdir(d)) {
        const std::string n = e->d_name;
        if (n != "." && n != "..") out.push_back(n);
      }
      ::closedir(d);
    }
    return out;
  }
  size_t temp_files() const {
    size_t k = 0;
    for (const auto& f : files()) k += f.find(".tmp-") != std::string::npos;
    return k;
  }
  std::string operator/(const std::string& name) const { return path + "/" + name; }
};

inline bool file_exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}

/// What a PNG looks like, in numbers a test can assert on.
struct PngStats {
  int width = 0, height = 0;
  size_t non_background = 0;       ///< pixels differing from white by more than a little
  size_t distinct = 0;             ///< distinct RGB values
  size_t dark = 0;                 ///< near-black pixels (bars, text, axes)
  size_t bluish = 0;               ///< light-blue pixels (panels)
  size_t reddish = 0;              ///< red pixels (nodes)
  size_t top_left_dark = 0;        ///< dark pixels in the top-left 35% x 10% (the title)
  std::vector<unsigned char> rgb;  ///< row-major from the top, 3 bytes per pixel

  bool has_color(int r, int g, int b, int tol, size_t at_least) const {
    size_t k = 0;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3)
      k += std::abs(rgb[i] - r) <= tol && std::abs(rgb[i + 1] - g) <= tol && std::abs(rgb[i + 2] - b) <= tol;
    return k >= at_least;
  }
};

inline PngStats png_stats(const std::string& path) {
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error("not a PNG: " + path);
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  PngStats s;
  s.width = dims[0];
  s.height = dims[1];
  const int nc = img->GetNumberOfScalarComponents();
  std::set<uint32_t> colors;
  s.rgb.resize(static_cast<size_t>(s.width) * s.height * 3);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
      const int r_ = p[0], g = nc >= 3 ? p[1] : p[0], b = nc >= 3 ? p[2] : p[0];
      const int row_from_top = s.height - 1 - y;  // VTK images start at the bottom
      auto* q = &s.rgb[(static_cast<size_t>(row_from_top) * s.width + x) * 3];
      q[0] = static_cast<unsigned char>(r_), q[1] = static_cast<unsigned char>(g), q[2] = static_cast<unsigned char>(b);
      colors.insert(static_cast<uint32_t>(r_ << 16 | g << 8 | b));
      if (r_ < 245 || g < 245 || b < 245) ++s.non_background;
      const bool dark = r_ < 90 && g < 90 && b < 90;
      s.dark += dark;
      s.bluish += b > 150 && b > r_ + 25 && r_ < 235;
      s.reddish += r_ > 150 && g < 110 && b < 100;
      if (dark && x < 0.35 * s.width && row_from_top < 0.10 * s.height) ++s.top_left_dark;
    }
  s.distinct = colors.size();
  return s;
}

/// Copies a PNG to $ORISTUDIO_RENDER_LOOK_DIR (if set) so a person can inspect it.
inline void keep_for_looking(const std::string& png, const std::string& name) {
  const char* dir = std::getenv("ORISTUDIO_RENDER_LOOK_DIR");
  if (!dir || !*dir) return;
  std::ifstream in(png, std::ios::binary);
  std::ofstream out(std::string(dir) + "/" + name, std::ios::binary);
  out << in.rdbuf();
}

/// Sets or unsets an environment variable for one scope.
struct EnvOverride {
  std::string name, old;
  bool had;
  EnvOverride(const std::string& n, const char* value) : name(n) {
    const char* o = std::getenv(n.c_str());
    had = o != nullptr;
    old = o ? o : "";
    if (value)
      ::setenv(n.c_str(), value, 1);
    else
      ::unsetenv(n.c_str());
  }
  ~EnvOverride() {
    if (had)
      ::setenv(name.c_str(), old.c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

}  // namespace rtest
