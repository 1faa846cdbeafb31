#include "oristudio/plugin_loader.h"

#include <dirent.h>
#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "base/text.h"

#ifndef ORISTUDIO_BUILD_PLUGIN_DIR
#define ORISTUDIO_BUILD_PLUGIN_DIR ""
#endif
#ifndef ORISTUDIO_BUILD_ROOT
#define ORISTUDIO_BUILD_ROOT ""
#endif
#ifndef ORISTUDIO_INSTALL_PLUGIN_DIR
#define ORISTUDIO_INSTALL_PLUGIN_DIR ""
#endif

namespace oristudio {

const char* to_string(PluginKind k) {
  switch (k) {
    case PluginKind::Pattern:
      return "pattern";
    case PluginKind::BarLaw:
      return "bar-law";
    case PluginKind::SpringLaw:
      return "spring-law";
    case PluginKind::Objective:
      return "objective";
  }
  return "?";
}

namespace {
bool is_dir(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}
bool is_file(const std::string& p) {
  struct stat st;
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}
std::string real_path(const std::string& p) {
  char buf[PATH_MAX];
  if (realpath(p.c_str(), buf)) return buf;
  return p;
}
std::string exe_dir() {
  char buf[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "";
  buf[n] = 0;
  std::string s(buf);
  return s.substr(0, s.find_last_of('/'));
}
bool starts_with(const std::string& s, const std::string& p) { return !p.empty() && s.compare(0, p.size(), p) == 0; }
}  // namespace

std::vector<std::string> default_plugin_dirs() {
  std::vector<std::string> dirs;
  const std::string exe = real_path(exe_dir());
  const std::string build_root = std::string(ORISTUDIO_BUILD_ROOT).empty() ? "" : real_path(ORISTUDIO_BUILD_ROOT);
  // The build tree's plugins serve executables that run from the build tree; installed ones
  // serve installed executables. Never both, so one plugin is never found twice by default.
  if (!build_root.empty() && starts_with(exe, build_root) && is_dir(ORISTUDIO_BUILD_PLUGIN_DIR)) {
    dirs.push_back(ORISTUDIO_BUILD_PLUGIN_DIR);
    return dirs;
  }
  const std::string rel = exe + "/../lib/oristudio/plugins";
  if (is_dir(rel))
    dirs.push_back(real_path(rel));
  else if (is_dir(ORISTUDIO_INSTALL_PLUGIN_DIR))
    dirs.push_back(ORISTUDIO_INSTALL_PLUGIN_DIR);
  else if (is_dir(ORISTUDIO_BUILD_PLUGIN_DIR))
    dirs.push_back(ORISTUDIO_BUILD_PLUGIN_DIR);
  return dirs;
}

PluginLoader::PluginLoader() {
  if (const char* env = getenv("ORISTUDIO_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string d;
    while (std::getline(ss, d, ':'))
      if (!d.empty()) path_.push_back(d);
  }
  for (const auto& d : default_plugin_dirs()) path_.push_back(d);
}

PluginLoader::~PluginLoader() {
  // Plugin objects may outlive the loader in user code; keep libraries mapped until exit.
}

void PluginLoader::prepend_path(const std::string& dir) {
  if (std::find(path_.begin(), path_.end(), dir) == path_.end()) path_.insert(path_.begin(), dir);
}

std::vector<std::string> PluginLoader::find_files(const std::string& name) const {
  std::vector<std::string> found;
  std::set<std::string> seen;
  for (const auto& d : path_) {
    const std::string f = d + "/ori-" + name + ".so";
    if (is_file(f) && seen.insert(real_path(f)).second) found.push_back(f);
  }
  return found;
}

bool PluginLoader::exists(const std::string& name) const { return !find_files(name).empty(); }

std::vector<std::string> PluginLoader::available_names() const {
  std::set<std::string> names;
  for (const auto& d : path_) {
    DIR* dir = opendir(d.c_str());
    if (!dir) continue;
    while (dirent* e = readdir(dir)) {
      std::string f = e->d_name;
      if (f.size() > 7 && f.compare(0, 4, "ori-") == 0 && f.compare(f.size() - 3, 3, ".so") == 0)
        names.insert(f.substr(4, f.size() - 7));
    }
    closedir(dir);
  }
  return {names.begin(), names.end()};
}

namespace {
std::string declared_list(const PluginManifest& m) {
  std::string s;
  for (const auto& p : m.plugins) s += (s.empty() ? "" : ", ") + p.second + " (" + to_string(p.first) + ")";
  return s;
}
PluginError wrong_kind(const std::string& name, const std::string& library, PluginKind is, PluginKind needed) {
  return PluginError("plugin '" + name + "' (" + library + ") is a " + to_string(is) + " plugin, but a " +
                     to_string(needed) + " is needed here");
}
}  // namespace

// Everything that can be checked without running the library's code: its manifest, its API
// version, and that none of its plugin names is taken by a library already loaded.
PluginManifest PluginLoader::checked_manifest(const std::string& file) const {
  PluginManifest m = read_plugin_manifest(file);
  if (m.api_version != ORISTUDIO_API_VERSION)
    throw PluginError("plugin library " + file + " was built against OriStudio plugin API version " +
                      std::to_string(m.api_version) + ", but this oristudio has API version " +
                      std::to_string(ORISTUDIO_API_VERSION) +
                      "; it was not loaded (none of its code ran): rebuild the plugin against this OriStudio "
                      "(find_package(OriStudio)) or remove it from the plugin path");
  for (const auto& p : m.plugins) {
    auto clash = plugins_.find(p.second);
    if (clash != plugins_.end() && real_path(clash->second.library) != real_path(file))
      throw PluginError("duplicate plugin name '" + p.second + "': registered by " + clash->second.library +
                        " and by " + file +
                        " (which was not loaded). Rename one of them or remove one library "
                        "from the plugin path.");
  }
  return m;
}

void PluginLoader::load_library(const std::string& file, const PluginManifest& manifest) {
  const std::string rp = real_path(file);
  if (loaded_files_.count(rp)) return;
  // From here on the library's code runs: its static constructors and those of the libraries
  // it needs (docs/plugins.md, "What loading a plugin executes").
  void* h = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char* e = dlerror();
    throw PluginError("cannot load plugin library " + file + ": " + (e ? e : "unknown error") +
                      ". Check its dependencies with `ldd " + file + "` or rebuild it against this OriStudio.");
  }
  using EntriesFn = const PluginEntry* (*)(int*);
  auto entries = reinterpret_cast<EntriesFn>(dlsym(h, "oristudio_plugin_entries"));
  if (!entries) {
    dlclose(h);
    throw PluginError("plugin library " + file +
                      " has no oristudio_plugin_entries entry; rebuild it with oristudio_add_plugin()");
  }
  int count = 0;
  const PluginEntry* list = entries(&count);
  std::set<std::pair<PluginKind, std::string>> declared(manifest.plugins.begin(), manifest.plugins.end()), registered;
  for (int k = 0; k < count; ++k) registered.emplace(list[k].kind, list[k].name);
  if (registered != declared || count != static_cast<int>(manifest.plugins.size())) {
    dlclose(h);
    std::string reg;
    for (const auto& p : registered) reg += (reg.empty() ? "" : ", ") + p.second + " (" + to_string(p.first) + ")";
    throw PluginError("plugin library " + file + " registers " + (reg.empty() ? "no plugin" : reg) +
                      " but its manifest declares " + declared_list(manifest) +
                      "; rebuild it with oristudio_add_plugin() and ORISTUDIO_REGISTER_*");
  }
  std::map<std::string, LoadedPlugin> mine;
  for (int k = 0; k < count; ++k) {
    const PluginEntry& e = list[k];
    LoadedPlugin lp;
    lp.entry = e;
    lp.library = file;
    try {
      lp.params = e.params();
    } catch (const std::exception& ex) {
      dlclose(h);
      throw PluginError("plugin '" + std::string(e.name) + "' in " + file +
                        " has an invalid parameter declaration: " + ex.what());
    }
    mine.emplace(e.name, std::move(lp));
  }
  for (auto& kv : mine) plugins_.emplace(kv.first, std::move(kv.second));
  handles_.push_back(h);
  loaded_files_[rp] = file;
}

const LoadedPlugin& PluginLoader::get(PluginKind kind, const std::string& name) {
  auto it = plugins_.find(name);
  if (it == plugins_.end()) {
    const auto files = find_files(name);
    if (files.size() > 1) {
      std::string list;
      for (const auto& f : files) list += "\n  " + f;
      throw PluginError("plugin '" + name + "' is found twice on the plugin path:" + list +
                        "\nremove one of them or drop its folder from ORISTUDIO_PLUGIN_PATH / plugin_paths");
    }
    if (files.size() == 1) {
      const PluginManifest m = checked_manifest(files[0]);
      auto declared = std::find_if(m.plugins.begin(), m.plugins.end(), [&](const auto& p) { return p.second == name; });
      if (declared == m.plugins.end())
        throw PluginError("library " + files[0] + " is named for plugin '" + name +
                          "' but does not declare it (it declares " + declared_list(m) +
                          "); it was not loaded. Rename the file or rebuild it with "
                          "oristudio_add_plugin(" +
                          name + " ...)");
      if (declared->first != kind) throw wrong_kind(name, files[0] + ", not loaded", declared->first, kind);
      load_library(files[0], m);
    }
    it = plugins_.find(name);
  }
  if (it == plugins_.end()) {
    std::string dirs;
    for (const auto& d : path_) dirs += (dirs.empty() ? "" : ", ") + d;
    throw PluginError("no " + std::string(to_string(kind)) + " plugin named '" + name + "'" +
                      did_you_mean(name, available_names()) + " (looked for ori-" + name +
                      ".so in: " + (dirs.empty() ? "<empty path>" : dirs) +
                      "); run `oristudio plugins` to list them, or add its folder to ORISTUDIO_PLUGIN_PATH");
  }
  if (it->second.entry.kind != kind) throw wrong_kind(name, it->second.library, it->second.entry.kind, kind);
  return it->second;
}

std::vector<const LoadedPlugin*> PluginLoader::load_all(std::vector<std::string>* errors) {
  for (const auto& name : available_names()) {
    const auto files = find_files(name);
    if (files.size() > 1) {
      if (errors) errors->push_back("plugin '" + name + "' is found twice: " + files[0] + " and " + files[1]);
    }
    for (const auto& f : files) {
      try {
        load_library(f, checked_manifest(f));
      } catch (const PluginError& e) {
        if (errors) errors->push_back(e.what());
      }
      break;
    }
  }
  std::vector<const LoadedPlugin*> out;
  for (const auto& kv : plugins_) out.push_back(&kv.second);
  return out;
}

template <class Ptr, class Factory>
static Ptr make(PluginLoader& L, PluginKind kind, const std::string& name, const ParamSet& p) {
  const LoadedPlugin& lp = L.get(kind, name);
  ParamSet q = p;
  std::string err;
  if (!q.complete(lp.params, &err)) throw PluginError(std::string(to_string(kind)) + " '" + name + "': " + err);
  auto f = reinterpret_cast<Factory>(lp.entry.factory);
  return f(q);
}

std::unique_ptr<PatternGenerator> PluginLoader::make_pattern(const std::string& n, const ParamSet& p) {
  return make<std::unique_ptr<PatternGenerator>, PatternFactory>(*this, PluginKind::Pattern, n, p);
}
std::unique_ptr<BarLaw> PluginLoader::make_bar_law(const std::string& n, const ParamSet& p) {
  return make<std::unique_ptr<BarLaw>, BarLawFactory>(*this, PluginKind::BarLaw, n, p);
}
std::unique_ptr<SpringLaw> PluginLoader::make_spring_law(const std::string& n, const ParamSet& p) {
  return make<std::unique_ptr<SpringLaw>, SpringLawFactory>(*this, PluginKind::SpringLaw, n, p);
}
std::unique_ptr<Objective> PluginLoader::make_objective(const std::string& n, const ParamSet& p) {
  return make<std::unique_ptr<Objective>, ObjectiveFactory>(*this, PluginKind::Objective, n, p);
}

}  // namespace oristudio
