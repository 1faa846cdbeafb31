// The project's one atomic file writer (core/src/base/atomic_file.cpp), used by the render layer and
// the studio: a file appears complete or not at all, failures name the file and leave no
// temporary behind, make_dirs creates missing parents and refuses a file in the way.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "base/atomic_file.h"

namespace fs = std::filesystem;
using namespace oristudio;

namespace {

struct Scratch {
  fs::path dir = fs::path(ORISTUDIO_BINARY_DIR) / "test-tmp" / ("atomic_file_" + std::to_string(getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& e : fs::recursive_directory_iterator(dir)) n.push_back(fs::relative(e.path(), dir).string());
    std::sort(n.begin(), n.end());
    return n;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("write_file_atomic writes and replaces whole files, leaving no temporary", "[core][atomic]") {
  Scratch s;
  const std::string f = (s.dir / "a.csv").string();
  write_file_atomic(f, "first, longer content\n");
  write_file_atomic(f, "second\n");
  CHECK(slurp(f) == "second\n");
  CHECK(s.names() == std::vector<std::string>{"a.csv"});
  CHECK(atomic_temp_path(f) == f + ".tmp-" + std::to_string(getpid()));
}

TEST_CASE("write_file_atomic failures name the file and remove the temporary", "[core][atomic]") {
  Scratch s;
  SECTION("a missing folder") {
    const std::string f = (s.dir / "no" / "x.txt").string();
    CHECK_THROWS_WITH(write_file_atomic(f, "x"), Catch::Contains(f) && Catch::Contains("cannot create temporary file"));
    CHECK(s.names().empty());
  }
  SECTION("a folder squatting on the name: the rename fails") {
    fs::create_directory(s.dir / "x.txt");
    CHECK_THROWS_WITH(write_file_atomic((s.dir / "x.txt").string(), "x"), Catch::Contains("rename failed"));
    CHECK(s.names() == std::vector<std::string>{"x.txt"});
  }
}

TEST_CASE("make_dirs creates missing parents and refuses a file in the way", "[core][atomic]") {
  Scratch s;
  make_dirs((s.dir / "a" / "b" / "c").string());
  CHECK(fs::is_directory(s.dir / "a" / "b" / "c"));
  make_dirs((s.dir / "a" / "b").string());  // existing: nothing to do
  { std::ofstream(s.dir / "file") << "x"; }
  CHECK_THROWS_WITH(make_dirs((s.dir / "file").string()), Catch::Contains("a file of that name is in the way"));
  CHECK_THROWS_WITH(make_dirs((s.dir / "file" / "sub").string()), Catch::Contains("cannot create folder"));
}
