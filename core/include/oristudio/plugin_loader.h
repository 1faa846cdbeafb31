#pragma once
// Finds plugin libraries on a search path and loads them with dlopen, on demand.
//
// Search path, in order: folders a workflow lists, $ORISTUDIO_PLUGIN_PATH (colon-separated),
// the build tree's plugin folder, the installed plugin folder. A plugin named N lives in a
// library ori-N.so; only the libraries a workflow names are opened, and each only after its
// manifest (read from the file, before dlopen) shows this API version and the plugin asked for.
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "oristudio/plugin.h"

namespace oristudio {

/// A loading failure, with a message that names the library and what to do.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a plugin library declares about itself in its ELF notes (oristudio/plugin.h): the API
/// version it was built against and each plugin it registers, read from the file's bytes
/// without loading it.
struct PluginManifest {
  int api_version = -1;
  std::vector<std::pair<PluginKind, std::string>> plugins;  ///< (kind, name), in link order
};

/// Reads the manifest of the library `file`; nothing of the library runs.
/// Throws PluginError naming the file when it is not a regular file, not a 64-bit ELF shared
/// library for this machine, or has no valid manifest (not built with oristudio_add_plugin()).
PluginManifest read_plugin_manifest(const std::string& file);
/// The same from the library's bytes; `file` names it in messages.
PluginManifest parse_plugin_manifest(const std::string& bytes, const std::string& file);

struct LoadedPlugin {
  PluginEntry entry;
  std::string library;  ///< path of the library it came from
  ParamSpecList params;
};

class PluginLoader {
 public:
  PluginLoader();
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  /// Adds a folder to the front of the search path (workflow `plugin_paths`).
  void prepend_path(const std::string& dir);
  const std::vector<std::string>& search_path() const { return path_; }

  /// Finds and loads plugin `name` of `kind`. Throws PluginError when it is missing, found
  /// twice, of another kind, or its library fails to load or has another API version. The
  /// library's manifest is checked before it is opened: a library of another API version, one
  /// without a manifest, or one that does not declare `name` (of `kind`) runs no code.
  const LoadedPlugin& get(PluginKind kind, const std::string& name);
  /// True if a library for `name` exists on the search path (does not load it).
  bool exists(const std::string& name) const;

  /// Loads every ori-*.so on the search path (for `oristudio plugins`). Libraries that fail
  /// are reported in `errors` rather than thrown.
  std::vector<const LoadedPlugin*> load_all(std::vector<std::string>* errors);
  /// Names of every plugin library found on the search path (not loaded).
  std::vector<std::string> available_names() const;

  std::unique_ptr<PatternGenerator> make_pattern(const std::string& name, const ParamSet& p);
  std::unique_ptr<BarLaw> make_bar_law(const std::string& name, const ParamSet& p);
  std::unique_ptr<SpringLaw> make_spring_law(const std::string& name, const ParamSet& p);
  std::unique_ptr<Objective> make_objective(const std::string& name, const ParamSet& p);

  /// Number of libraries opened so far.
  int libraries_loaded() const { return static_cast<int>(handles_.size()); }

 private:
  PluginManifest checked_manifest(const std::string& file) const;
  void load_library(const std::string& file, const PluginManifest& manifest);
  std::vector<std::string> find_files(const std::string& name) const;
  std::vector<std::string> path_;
  std::vector<void*> handles_;
  std::map<std::string, std::string> loaded_files_;  // realpath -> plugin library name
  std::map<std::string, LoadedPlugin> plugins_;      // plugin name -> plugin
};

/// Installed and build-tree plugin folders compiled into the core.
std::vector<std::string> default_plugin_dirs();

}  // namespace oristudio
