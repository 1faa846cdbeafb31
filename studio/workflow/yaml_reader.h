#pragma once
// Reading a workflow's YAML: every value goes through one typed reader, every problem is
// collected as `file:line:column: key.path: message` (or `file:(--set): key.path: ...` for a
// value given on the command line). The rules (docs/workflow.md, "Values"):
//  * numbers and booleans are plain YAML scalars; a quoted "20" or "false" is a string and is
//    refused where a number or a boolean is expected;
//  * integers are read as 64-bit and checked against their declared range, which never exceeds
//    what the field holds (so nothing wraps), and indices are checked against what they index;
//  * NaN and infinities are refused (except where a declaration admits +inf, "no limit");
//  * mapping keys are plain names; a repeated key is an error.
#include <yaml-cpp/yaml.h>

#include <climits>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "base/options.h"
#include <oristudio/plugin_loader.h>

namespace oristudio::studio {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  /// "file:line:col: key.path" (or "file:(--set): key.path" for a node that came from --set).
  std::string where(const YAML::Node& n, const std::string& path) const;
  void error(const YAML::Node& n, const std::string& path, const std::string& msg) {
    errors_.push_back(where(n, path) + ": " + msg);
  }
  /// A message that already carries its location.
  void raw(const std::string& msg) { errors_.push_back(msg); }
  bool ok() const { return errors_.empty(); }
  const std::vector<std::string>& errors() const { return errors_; }
  /// Nodes that came from --set: their marks refer to the command line, not the file.
  void mark_overridden(const YAML::Node& n);
  /// A relative path written in the workflow, as a path from the current folder.
  std::string relative_to_workflow(const std::string& p) const;

  /// The keys of `map`, in order. Reports a node that is not a mapping, keys that are not plain
  /// names, repeated keys, keys not in `allowed` (with a did-you-mean; `allowed` empty: any name)
  /// and missing `required` ones. Returns the good keys; nothing when `map` is not a mapping.
  std::optional<std::vector<std::string>> keys(const YAML::Node& map, const std::string& path,
                                               const std::vector<std::string>& allowed,
                                               const std::vector<std::string>& required = {});
  /// Like keys(), true when nothing was reported.
  bool check_keys(const YAML::Node& map, const std::string& path, const std::vector<std::string>& allowed,
                  const std::vector<std::string>& required = {});

  /// A value of the declared type, admitted by the declared range or choices (OptionInfo::admits).
  std::optional<ParamValue> value(const YAML::Node& n, const std::string& path, const OptionInfo& o);
  std::optional<double> real(const YAML::Node& n, const std::string& path, double lo = -INFINITY, double hi = INFINITY,
                             bool lo_open = false, bool hi_open = false);
  std::optional<long> integer(const YAML::Node& n, const std::string& path, long lo = LONG_MIN, long hi = LONG_MAX);
  std::optional<bool> boolean(const YAML::Node& n, const std::string& path);
  std::optional<std::string> string(const YAML::Node& n, const std::string& path);
  /// One of `choices` (with a did-you-mean); `noun` names what a value is in the message.
  std::optional<std::string> choice(const YAML::Node& n, const std::string& path,
                                    const std::vector<std::string>& choices, const std::string& noun = "");
  /// A component name x, y or z as 0, 1, 2.
  std::optional<int> component(const YAML::Node& n, const std::string& path);

  /// A plugin parameter block: keys are checked against the plugin's declaration, values
  /// through value(). `extra_keys` are other keys allowed in the block (read elsewhere); `at`:
  /// where to point when `map` is absent.
  std::optional<ParamSet> params(const YAML::Node& map, const std::string& path, const LoadedPlugin& lp,
                                 const std::vector<std::string>& extra_keys = {}, const YAML::Node& at = YAML::Node());

  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  static std::string list(const std::vector<std::string>& v);
  /// "a list", "a mapping", "nothing" or "'text'": what a node is, for messages.
  static std::string shown(const YAML::Node& n);

 private:
  /// A scalar of `type`; `choices` (the range in words) is what a value of a choice must be.
  std::optional<ParamValue> scalar(const YAML::Node& n, const std::string& path, ParamType type,
                                   const std::string& choices = "");
  std::string file_;
  std::vector<std::string> errors_;
  std::vector<YAML::Node> overridden_;
};

/// --set key.path=value: walks (and creates) the path; numeric segments index sequences. A value
/// of ~ or null removes the key instead (--unset key.path is passed as key.path=~). Returns the
/// node set, or nothing for a removal. Throws WorkflowError (workflow.h) on a bad edit.
std::optional<YAML::Node> apply_override(YAML::Node root, const std::string& spec, const std::string& file);

}  // namespace oristudio::studio
