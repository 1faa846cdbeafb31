#include <signal.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cstdlib>
#include <fstream>

#include "test_util.h"

using namespace oristudio::render;

TEST_CASE("DisplayGuard starts a private Xvfb and stops it again", "[render][display]") {
  rtest::EnvOverride no_display("DISPLAY", nullptr);
  int pid = -1;
  std::string display, lock;
  {
    DisplayGuard g;
    INFO(g.message());
    REQUIRE(g.available());
    REQUIRE(g.started_xvfb());
    pid = g.xvfb_pid();
    REQUIRE(pid > 0);
    CHECK(::kill(pid, 0) == 0);
    const char* d = std::getenv("DISPLAY");
    REQUIRE(d != nullptr);
    display = d;
    REQUIRE(display.size() > 1);
    CHECK(display[0] == ':');
    const std::string n = display.substr(1);
    CHECK(std::atoi(n.c_str()) >= 90);
    lock = "/tmp/.X" + n + "-lock";
    CHECK(rtest::file_exists(lock));
    CHECK(rtest::file_exists("/tmp/.X11-unix/X" + n));

    // A nested guard reuses the display instead of starting a second server.
    DisplayGuard inner;
    CHECK(inner.available());
    CHECK_FALSE(inner.started_xvfb());
    CHECK(inner.xvfb_pid() == -1);
  }
  // The destructor reaped the child, so the pid no longer exists at all (not even a zombie).
  errno = 0;
  CHECK(::kill(pid, 0) == -1);
  CHECK(errno == ESRCH);
  // The lock is gone, or (tests run in parallel) already another server's on the same number.
  if (rtest::file_exists(lock)) {
    std::ifstream in(lock);
    long owner = -1;
    in >> owner;
    CHECK(owner != pid);
  }
  CHECK(std::getenv("DISPLAY") == nullptr);  // environment restored
}

TEST_CASE("DisplayGuard explains a missing Xvfb", "[render][display]") {
  rtest::EnvOverride no_display("DISPLAY", nullptr);
  rtest::ScratchDir empty_path;
  rtest::EnvOverride path("PATH", empty_path.path.c_str());
  DisplayGuard g;
  CHECK_FALSE(g.available());
  CHECK_FALSE(g.started_xvfb());
  CHECK_THAT(g.message(), Catch::Contains("install xvfb (scripts/setup-deps.sh) or set DISPLAY"));
  CHECK(std::getenv("DISPLAY") == nullptr);
}

TEST_CASE("DisplayGuard reports a DISPLAY that nobody serves", "[render][display]") {
  rtest::EnvOverride dead("DISPLAY", ":189");
  DisplayGuard g;
  CHECK_FALSE(g.available());
  CHECK_FALSE(g.started_xvfb());
  CHECK_THAT(g.message(), Catch::Contains(":189"));
  CHECK(std::string(std::getenv("DISPLAY")) == ":189");  // left alone
}
