#pragma once
// What the plugin kinds share: the registry every plugin library fills, the entry each
// registration adds, and the ELF notes of the plugin manifest. A plugin includes its kind's
// header (pattern_plugin.h, law_plugin.h, objective_plugin.h), which includes this one.
//
// The plugin manifest: every library carries, in its ELF note section ".note.oristudio", the
// API version it was built against (written by oristudio_add_plugin's generated entry file) and
// one note per registered plugin, its kind and name (written by ORISTUDIO_REGISTER_*). The
// loader reads these notes from the file before it opens the library (dlopen), so a library of
// another API version, or one that is not an OriStudio plugin, is refused before any of its
// code runs (docs/plugins.md, "What loading a plugin executes"). Hence NAME must be a string
// literal.
#include <cstdint>
#include <memory>
#include <vector>

#include "oristudio/params.h"
#include "oristudio/version.h"

namespace oristudio {

enum class PluginKind { Pattern, BarLaw, SpringLaw, Objective };
const char* to_string(PluginKind k);

using ParamsFunction = ParamSpecList (*)();

/// One registered plugin, as a library exports it.
struct PluginEntry {
  PluginKind kind;
  const char* name;
  const char* doc;
  ParamsFunction params;
  void* factory;  ///< by kind: PatternFactory, BarLawFactory, SpringLawFactory or ObjectiveFactory
};

namespace detail {
/// Per-library registry (hidden visibility: every plugin library has its own).
inline std::vector<PluginEntry>& local_plugin_registry() {
  static std::vector<PluginEntry> r;
  return r;
}
struct Registrar {
  Registrar(PluginKind kind, const char* name, const char* doc, ParamsFunction params, void* f) {
    local_plugin_registry().push_back(PluginEntry{kind, name, doc, params, f});
  }
};
template <class T, class Base>
std::unique_ptr<Base> make_plugin(const ParamSet& p) {
  return std::make_unique<T>(p);
}

/// The ELF note records of the plugin manifest (owner "OriStudio"), laid out as the ELF
/// specification lays out a note: namesz, descsz, type, the owner name and the descriptor, each
/// padded to 4 bytes. core/src/plugin/plugin_manifest.cpp reads them.
constexpr std::uint32_t kNoteApiVersion = 1;  ///< descriptor: uint32 API version
constexpr std::uint32_t kNotePlugin = 2;      ///< descriptor: uint32 PluginKind, then the name (NUL-terminated)
struct ApiVersionNote {
  std::uint32_t namesz, descsz, type;
  char owner[12];
  std::uint32_t version;
};
template <std::size_t N>  // N = sizeof the name literal, NUL included
struct PluginNote {
  std::uint32_t namesz, descsz, type;
  char owner[12];
  std::uint32_t kind;
  char name[(N + 3) / 4 * 4];
};
}  // namespace detail

}  // namespace oristudio

#define ORISTUDIO_CONCAT_(a, b) a##b
#define ORISTUDIO_CONCAT(a, b) ORISTUDIO_CONCAT_(a, b)
// The section is allocated and of type SHT_NOTE (its name starts with ".note"), so
// `readelf -n ori-<name>.so` lists the manifest.
#define ORISTUDIO_PLUGIN_NOTE_SECTION __attribute__((used, section(".note.oristudio"), aligned(4)))
#define ORISTUDIO_REGISTER_(KIND, BASE, CLASS, NAME, DOC)                                                        \
  ORISTUDIO_PLUGIN_NOTE_SECTION static const ::oristudio::detail::PluginNote<sizeof(NAME)> ORISTUDIO_CONCAT(     \
      ori_plugin_note_, __LINE__) = {                                                                            \
      10,          static_cast<std::uint32_t>(4 + (sizeof(NAME) + 3) / 4 * 4), ::oristudio::detail::kNotePlugin, \
      "OriStudio", static_cast<std::uint32_t>(::oristudio::PluginKind::KIND),  NAME};                            \
  static ::oristudio::detail::Registrar ORISTUDIO_CONCAT(ori_registrar_, __LINE__)(                              \
      ::oristudio::PluginKind::KIND, NAME, DOC, &CLASS::Params,                                                  \
      reinterpret_cast<void*>(&::oristudio::detail::make_plugin<CLASS, ::oristudio::BASE>))
