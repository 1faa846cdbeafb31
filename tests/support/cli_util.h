#pragma once
// Shared by the tests that drive the oristudio CLI: files, scratch folders under the build tree,
// and runs of the CLI as child processes (to send them signals or run two at once).
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace clitest {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Scratch folders of this test process, under the build tree; removed when the process ends.
inline const fs::path& scratch_root() {
  static const fs::path root = fs::path(ORISTUDIO_BINARY_DIR) / "test-tmp" / ("studio_" + std::to_string(getpid()));
  static struct Cleanup {
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(root, ec);
    }
  } cleanup;
  return root;
}

// A fresh scratch folder (names are unique across the studio tests).
inline fs::path scratch(const std::string& name) {
  const fs::path d = scratch_root() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A run of the CLI as a child process; its stdout and stderr go to files in its folder.
struct Child {
  pid_t pid = -1;
  fs::path dir;
  std::string err() const { return slurp(dir / "child.stderr"); }
};

// Starts `oristudio ARGS` in `cwd`, without the caller's ORISTUDIO_PLUGIN_PATH; `signal_spec`,
// when not empty, is its ORISTUDIO_TEST_SIGNAL (studio/common/interrupt.h).
inline Child spawn(const std::vector<std::string>& args, const fs::path& cwd, const std::string& signal_spec = "") {
  Child c;
  c.dir = cwd;
  const std::string err = (cwd / "child.stderr").string(), out = (cwd / "child.stdout").string();
  c.pid = fork();
  if (c.pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(127);
    unsetenv("ORISTUDIO_PLUGIN_PATH");
    if (!signal_spec.empty()) setenv("ORISTUDIO_TEST_SIGNAL", signal_spec.c_str(), 1);
    const int fo = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fo, 1);
    dup2(fe, 2);
    std::string exe = ORISTUDIO_CLI;
    std::vector<std::string> copy = args;
    std::vector<char*> argv = {exe.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  REQUIRE(c.pid > 0);
  return c;
}

// The exit code of a child, or 128 + the signal that ended it.
inline int wait_for(const Child& c) {
  int status = 0;
  REQUIRE(waitpid(c.pid, &status, 0) == c.pid);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Waits until a child has stopped itself (SIGSTOP at its signal point).
inline void wait_stopped(const Child& c) {
  int status = 0;
  REQUIRE(waitpid(c.pid, &status, WUNTRACED) == c.pid);
  REQUIRE(WIFSTOPPED(status));
}

inline int run(const std::vector<std::string>& args, const fs::path& cwd, const std::string& signal_spec = "") {
  return wait_for(spawn(args, cwd, signal_spec));
}

inline fs::path workflow(const std::string& name) { return fs::path(ORISTUDIO_SOURCE_DIR) / "workflows" / name; }

// Every regular file below `dir`, relative, with its content.
inline std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return m;
}

// Hidden run folders (.NAME.run-*) beside `target`.
inline std::vector<fs::path> run_folders(const fs::path& target) {
  std::vector<fs::path> r;
  const std::string prefix = "." + target.filename().string() + ".run-";
  for (const auto& e : fs::directory_iterator(target.parent_path()))
    if (e.path().filename().string().rfind(prefix, 0) == 0) r.push_back(e.path());
  return r;
}

// Edits that leave out the slow outputs (PNG frames, VTU, plots), and quiet.
inline const std::vector<std::string> kQuick = {"--set", "output.png=false",   "--set", "output.vtu=false",
                                                "--set", "output.plots=false", "-q"};

// `a` followed by `more`.
inline std::vector<std::string> args(std::vector<std::string> a, const std::vector<std::string>& more = kQuick) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

}  // namespace clitest
