#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "test_util.h"

using namespace oristudio::render;
using rtest::folded_sheet;

TEST_CASE("writes into a missing folder throw and create nothing", "[render][atomic]") {
  rtest::ScratchDir dir;
  const std::string missing = dir / "no/such/folder";
  CHECK_THROWS_WITH(write_vtu_series({folded_sheet(1, 0)}, missing, "s"), Catch::Contains(missing + "/s_0000.vtu"));
  CHECK(dir.files().empty());
}

TEST_CASE("a regular file in place of the folder makes the write throw", "[render][atomic]") {
  rtest::ScratchDir dir;
  { std::ofstream(dir / "plain") << "x"; }
  CHECK_THROWS_AS(write_vtu_series({folded_sheet(1, 0)}, dir / "plain", "s"), std::runtime_error);
  CHECK(dir.files().size() == 1);
}

TEST_CASE("a failed rename removes the temporary file", "[render][atomic]") {
  rtest::ScratchDir dir;
  // A directory squatting on the target name lets open() of the temp succeed but rename() fail.
  REQUIRE(::mkdir((dir / "s_0000.vtu").c_str(), 0755) == 0);
  CHECK_THROWS_WITH(write_vtu_series({folded_sheet(1, 0)}, dir.path, "s"),
                    Catch::Contains("s_0000.vtu") && Catch::Contains("rename"));
  CHECK(dir.temp_files() == 0);
  CHECK(dir.files().size() == 1);  // only the squatter
}

TEST_CASE("a read-only folder makes the write throw", "[render][atomic]") {
  if (::geteuid() == 0) {
    WARN("running as root: permissions do not stop root, skipping the read-only folder case");
    return;
  }
  rtest::ScratchDir dir;
  const std::string ro = dir / "ro";
  REQUIRE(::mkdir(ro.c_str(), 0555) == 0);
  CHECK_THROWS_WITH(write_vtu_series({folded_sheet(1, 0)}, ro, "s"), Catch::Contains(ro));
  ::chmod(ro.c_str(), 0755);
  CHECK(rtest::ScratchDir::files_in(ro).empty());
}

TEST_CASE("rewriting a series replaces the old files completely", "[render][atomic]") {
  rtest::ScratchDir dir;
  std::vector<Frame> three{folded_sheet(2, 0, 0), folded_sheet(2, 0.1, 1), folded_sheet(2, 0.2, 2)};
  write_vtu_series(three, dir.path, "s");
  const auto again = write_vtu_series({folded_sheet(1, 0, 5)}, dir.path, "s");
  std::ifstream in(again.back());
  std::stringstream pvd;
  pvd << in.rdbuf();
  CHECK(pvd.str().find("timestep=\"5\"") != std::string::npos);
  CHECK(pvd.str().find("s_0001.vtu") == std::string::npos);
  CHECK(dir.temp_files() == 0);
}

TEST_CASE("a PNG into a missing folder throws after rendering", "[render][atomic]") {
  DisplayGuard guard;
  INFO(guard.message());
  REQUIRE(guard.available());
  rtest::ScratchDir dir;
  const std::string png = dir / "gone/plot.png";
  Series s;
  s.name = "a";
  s.x = {0, 1};
  s.y = {0, 1};
  CHECK_THROWS_WITH(render_plot({s}, {}, png), Catch::Contains(png));
  CHECK_THROWS_WITH(render_snapshot(folded_sheet(1, 0), {}, png), Catch::Contains(png));
  CHECK(dir.files().empty());
}
