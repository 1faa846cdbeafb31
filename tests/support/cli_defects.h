#pragma once
// Helpers of the CLI defect tests (cli_errors_test.cpp, loader_defects_test.cpp): run `oristudio`
// in a scratch folder (cli_util.h), derive workflows with one defect, and find located messages in
// stderr.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef ORISTUDIO_CLI
#error "ORISTUDIO_CLI must be the path of the oristudio executable"
#endif
#ifndef ORISTUDIO_SOURCE_DIR
#error "ORISTUDIO_SOURCE_DIR must be the repository root"
#endif

#include "support/cli_util.h"

namespace cli_test {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

using clitest::scratch;
using clitest::slurp;
using clitest::spit;

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CliResult {
  int rc = -1;
  std::string out, err;
};

// Runs `oristudio ARGS` in `cwd` without any ORISTUDIO_PLUGIN_PATH of the caller.
inline CliResult cli(const std::string& args, const fs::path& cwd) {
  const fs::path o = cwd / "cli.stdout", e = cwd / "cli.stderr";
  const std::string cmd = "cd " + quote(cwd.string()) + " && env -u ORISTUDIO_PLUGIN_PATH " + quote(ORISTUDIO_CLI) +
                          " " + args + " > " + quote(o.string()) + " 2> " + quote(e.string());
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.rc = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
  r.out = slurp(o);
  r.err = slurp(e);
  fs::remove(o);
  fs::remove(e);
  return r;
}

inline const std::string& base_workflow() {
  static const std::string text = slurp(fs::path(ORISTUDIO_SOURCE_DIR) / "workflows" / "one-crease.yaml");
  return text;
}

// `text` with the single occurrence of `from` replaced by `to`.
inline std::string derive(const std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  INFO("looking for '" << from << "' in the workflow");
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  return text.substr(0, at) + to + text.substr(at + from.size());
}
inline std::string derive(const std::string& from, const std::string& to) { return derive(base_workflow(), from, to); }

// Drops the design block (the lines from "design:" to the next top-level key).
inline std::string without_design(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  bool in_design = false;
  while (std::getline(in, line)) {
    if (line.rfind("design:", 0) == 0) {
      in_design = true;
      continue;
    }
    if (in_design && !line.empty() && line[0] != ' ' && line[0] != '#') in_design = false;
    if (!in_design) out += line + "\n";
  }
  return out;
}

struct Loc {
  int line = 0, column = 0;
};
// 1-based line and column of the first `needle` in `text`, plus `offset` characters.
inline Loc locate(const std::string& text, const std::string& needle, size_t offset = 0) {
  const auto at = text.find(needle);
  INFO("locating '" << needle << "'");
  REQUIRE(at != std::string::npos);
  const size_t pos = at + offset;
  Loc l;
  l.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
  const auto bol = text.rfind('\n', pos == 0 ? 0 : pos - 1);
  l.column = static_cast<int>(bol == std::string::npos || pos == 0 ? pos + 1 : pos - bol);
  return l;
}
inline std::string prefix(const fs::path& file, Loc l, const std::string& key) {
  return file.string() + ":" + std::to_string(l.line) + ":" + std::to_string(l.column) + ": " + key + ": ";
}

inline std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  std::string l;
  while (std::getline(in, l)) v.push_back(l);
  return v;
}
// The stderr line that starts with `start` (empty if none).
inline std::string line_starting(const std::string& err, const std::string& start) {
  for (const auto& l : lines_of(err))
    if (l.rfind(start, 0) == 0) return l;
  return "";
}

// Writes `text` as NAME.yaml into a scratch folder, runs it, checks exit 2 and that nothing was
// written. Returns stderr and the path of the workflow.
struct BadRun {
  fs::path file;
  std::string err;
};
inline BadRun run_bad(const std::string& name, const std::string& text, const std::string& extra = "") {
  const fs::path dir = scratch(name);
  const fs::path file = dir / (name + ".yaml");
  spit(file, text);
  const fs::path out = dir / "new-out";
  const CliResult r = cli("run " + quote(file.string()) + " -o " + quote(out.string()) + " " + extra, dir);
  INFO("stderr:\n" << r.err);
  CHECK(r.rc == 2);
  CHECK_THAT(r.err, Contains("nothing was written"));
  CHECK_FALSE(fs::exists(out));          // -o folder not created
  CHECK_FALSE(fs::exists(dir / "out"));  // nor the workflow's own output.dir (relative to cwd)
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  CHECK(left == std::vector<std::string>{file.filename().string()});
  return {file, r.err};
}

// The message of one located error: FILE:LINE:COL: KEY: ... containing every `parts`.
inline void expect_message(const BadRun& r, Loc at, const std::string& key, const std::vector<std::string>& parts) {
  const std::string start = prefix(r.file, at, key);
  const std::string line = line_starting(r.err, start);
  INFO("expected a line starting with: " << start << "\nstderr:\n" << r.err);
  REQUIRE_FALSE(line.empty());
  for (const auto& p : parts) CHECK_THAT(line, Contains(p));
}

inline int count_lines_with(const std::string& err, const std::string& part) {
  int n = 0;
  for (const auto& l : lines_of(err)) n += l.find(part) != std::string::npos;
  return n;
}

}  // namespace

}  // namespace cli_test
