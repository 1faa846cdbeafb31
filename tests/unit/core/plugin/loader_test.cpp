// Tests of oristudio::PluginLoader (core/src/plugin/plugin_loader.cpp) with real plugin libraries built
// by tests/unit/core/plugin/CMakeLists.txt into ORISTUDIO_TEST_PLUGIN_DIR/<case>/:
//   good/     ori-test-good.so (pattern) and ori-test-other.so (bar law)
//   badver/   ori-test-badver.so, built with API_VERSION 999
//   dup-a/    ori-test-dupa.so registering "test-dupa" and "test-dup"
//   dup-b/    ori-test-dupb.so registering "test-dupb" and "test-dup"
//   same-a/, same-b/   the same ori-test-same.so in two folders
//   noentry/  ori-test-noentry.so, a shared library without the manifest and entry points
//   broken/   ori-broken.so, a text file (not ELF)
//   ctor/, ctor-badver/  ori-test-ctor.so and ori-test-ctor-badver.so (API version 999), whose
//             static constructors write <folder>/constructor-ran (noentry's does too)
#include <catch2/catch.hpp>

#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "oristudio/plugin_loader.h"
#include "oristudio/version.h"

#ifndef ORISTUDIO_TEST_PLUGIN_DIR
#error "ORISTUDIO_TEST_PLUGIN_DIR must point at the folder of the test plugins"
#endif

using namespace oristudio;
using Catch::Matchers::Contains;

namespace {

const std::string kDir = ORISTUDIO_TEST_PLUGIN_DIR;
std::string dir(const std::string& c) { return kDir + "/" + c; }

// Keeps ORISTUDIO_PLUGIN_PATH out of (or set for) one test and restores it afterwards.
class EnvGuard {
 public:
  explicit EnvGuard(const char* value = nullptr) {
    if (const char* old = getenv("ORISTUDIO_PLUGIN_PATH")) {
      had_ = true;
      old_ = old;
    }
    if (value)
      setenv("ORISTUDIO_PLUGIN_PATH", value, 1);
    else
      unsetenv("ORISTUDIO_PLUGIN_PATH");
  }
  ~EnvGuard() {
    if (had_)
      setenv("ORISTUDIO_PLUGIN_PATH", old_.c_str(), 1);
    else
      unsetenv("ORISTUDIO_PLUGIN_PATH");
  }

 private:
  bool had_ = false;
  std::string old_;
};

// The message of the PluginError `f` throws; fails the test if it throws nothing or another type.
template <class F>
std::string plugin_error(F&& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL("expected a PluginError, got another exception: " << e.what());
  }
  FAIL("expected a PluginError, nothing was thrown");
  return "";
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

}  // namespace

TEST_CASE("a valid plugin is found, loaded once and constructed from validated parameters", "[loader]") {
  EnvGuard env;
  PluginLoader L;
  L.prepend_path(dir("good"));
  REQUIRE(L.search_path().front() == dir("good"));

  CHECK(L.exists("test-good"));
  CHECK(L.exists("test-other"));
  CHECK_FALSE(L.exists("test-nothing-like-this"));
  CHECK(L.libraries_loaded() == 0);  // exists() only looks at file names
  const auto names = L.available_names();
  CHECK(contains(names, "test-good"));
  CHECK(contains(names, "test-other"));
  CHECK(L.libraries_loaded() == 0);

  const LoadedPlugin& lp = L.get(PluginKind::Pattern, "test-good");
  CHECK(lp.entry.kind == PluginKind::Pattern);
  CHECK(std::string(lp.entry.name) == "test-good");
  CHECK(lp.library == dir("good") + "/ori-test-good.so");
  REQUIRE(lp.params.find("length") != nullptr);
  CHECK(lp.params.find("length")->required());
  REQUIRE(lp.params.find("count") != nullptr);
  CHECK_FALSE(lp.params.find("count")->required());
  // Only the library asked for is opened: ori-test-other.so in the same folder stays closed,
  // and so do the built-in plugins of the default path.
  CHECK(L.libraries_loaded() == 1);
  L.get(PluginKind::Pattern, "test-good");
  CHECK(L.libraries_loaded() == 1);

  ParamSet ps;
  ps.set("length", 2.5);
  auto gen = L.make_pattern("test-good", ps);
  REQUIRE(gen);
  const Pattern p = gen->generate();
  REQUIRE(p.num_nodes() == 2);
  CHECK(p.nodes(1, 0) == 2.5);
  CHECK(L.libraries_loaded() == 1);

  // Missing required parameter and out-of-range value are refused with the parameter's name.
  const std::string missing = plugin_error([&] { L.make_pattern("test-good", ParamSet()); });
  CHECK_THAT(missing, Contains("test-good") && Contains("length"));
  ParamSet bad;
  bad.set("length", -1.0);
  const std::string range = plugin_error([&] { L.make_pattern("test-good", bad); });
  CHECK_THAT(range, Contains("length"));

  // The bar law next to it loads on demand, as a second library.
  ParamSet k;
  auto law = L.make_bar_law("test-other", k);
  REQUIRE(law);
  CHECK(law->evaluate(2.0, 1.0).U == Approx(0.5));
  CHECK(L.libraries_loaded() == 2);
}

TEST_CASE("a plugin built against another API version is refused, naming the file and both versions", "[loader]") {
  EnvGuard env;
  PluginLoader L;
  L.prepend_path(dir("badver"));
  REQUIRE(L.exists("test-badver"));
  const std::string file = dir("badver") + "/ori-test-badver.so";
  const std::string m = plugin_error([&] { L.get(PluginKind::Pattern, "test-badver"); });
  CHECK_THAT(m, Contains(file));
  CHECK_THAT(m, Contains("version 999"));
  CHECK_THAT(m, Contains("version " + std::to_string(ORISTUDIO_API_VERSION)));
  CHECK_THAT(m, Contains("rebuild"));
  CHECK(L.libraries_loaded() == 0);
  // Refused for good: asking again gives the same answer, never a half-registered plugin.
  const std::string again = plugin_error([&] { L.get(PluginKind::Pattern, "test-badver"); });
  CHECK_THAT(again, Contains("version 999"));
  CHECK(L.libraries_loaded() == 0);

  // load_all reports it instead of throwing, and still loads the others.
  std::vector<std::string> errors;
  auto all = L.load_all(&errors);
  bool reported = false;
  for (const auto& e : errors) reported |= e.find(file) != std::string::npos && e.find("999") != std::string::npos;
  CHECK(reported);
  bool has_badver = false, has_builtin = false;
  for (const auto* p : all) {
    has_badver |= std::string(p->entry.name) == "test-badver";
    has_builtin |= std::string(p->entry.name) == "one-crease";
  }
  CHECK_FALSE(has_badver);
  CHECK(has_builtin);
}

TEST_CASE("two libraries registering the same plugin name: the error names both files", "[loader]") {
  EnvGuard env;
  const std::string a = dir("dup-a") + "/ori-test-dupa.so", b = dir("dup-b") + "/ori-test-dupb.so";
  SECTION("through get") {
    PluginLoader L;
    L.prepend_path(dir("dup-b"));
    L.prepend_path(dir("dup-a"));
    CHECK(L.get(PluginKind::Pattern, "test-dupa").library == a);
    CHECK(L.get(PluginKind::Pattern, "test-dup").library == a);
    const std::string m = plugin_error([&] { L.get(PluginKind::Pattern, "test-dupb"); });
    CHECK_THAT(m, Contains("duplicate plugin name 'test-dup'"));
    CHECK_THAT(m, Contains(a));
    CHECK_THAT(m, Contains(b));
    CHECK_THAT(m, Contains("Rename") || Contains("remove"));
    CHECK(L.libraries_loaded() == 1);
    // The first library's plugins are still usable.
    CHECK(L.get(PluginKind::Pattern, "test-dup").library == a);
  }
  SECTION("through load_all") {
    PluginLoader L;
    L.prepend_path(dir("dup-b"));
    L.prepend_path(dir("dup-a"));
    std::vector<std::string> errors;
    L.load_all(&errors);
    bool reported = false;
    for (const auto& e : errors)
      reported |=
          e.find("test-dup") != std::string::npos && e.find(a) != std::string::npos && e.find(b) != std::string::npos;
    CHECK(reported);
  }
}

TEST_CASE("the same library file name in two folders of the path is reported with both paths", "[loader]") {
  EnvGuard env;
  const std::string a = dir("same-a") + "/ori-test-same.so", b = dir("same-b") + "/ori-test-same.so";
  PluginLoader L;
  L.prepend_path(dir("same-b"));
  L.prepend_path(dir("same-a"));
  const std::string m = plugin_error([&] { L.get(PluginKind::Pattern, "test-same"); });
  CHECK_THAT(m, Contains("test-same"));
  CHECK_THAT(m, Contains("twice"));
  CHECK_THAT(m, Contains(a));
  CHECK_THAT(m, Contains(b));
  CHECK_THAT(m, Contains("ORISTUDIO_PLUGIN_PATH") || Contains("plugin_paths"));
  CHECK(L.libraries_loaded() == 0);

  std::vector<std::string> errors;
  L.load_all(&errors);
  bool reported = false;
  for (const auto& e : errors)
    reported |=
        e.find("test-same") != std::string::npos && e.find(a) != std::string::npos && e.find(b) != std::string::npos;
  CHECK(reported);

  // One folder only: fine.
  PluginLoader one;
  one.prepend_path(dir("same-a"));
  CHECK(one.get(PluginKind::Pattern, "test-same").library == a);
}

TEST_CASE("a file that is not a shared library: the message names it and says what to do", "[loader]") {
  EnvGuard env;
  const std::string file = dir("broken") + "/ori-broken.so";
  PluginLoader L;
  L.prepend_path(dir("broken"));
  REQUIRE(L.exists("broken"));
  const std::string m = plugin_error([&] { L.get(PluginKind::Pattern, "broken"); });
  CHECK_THAT(m, Contains("cannot load plugin library " + file));
  CHECK_THAT(m, Contains("not an ELF file"));
  CHECK_THAT(m, Contains("Rebuild") || Contains("ldd"));
  CHECK(L.libraries_loaded() == 0);

  std::vector<std::string> errors;
  REQUIRE_NOTHROW(L.load_all(&errors));
  bool reported = false;
  for (const auto& e : errors) reported |= e.find(file) != std::string::npos;
  CHECK(reported);
}

TEST_CASE("a shared library without the plugin entry points is refused", "[loader]") {
  EnvGuard env;
  const std::string file = dir("noentry") + "/ori-test-noentry.so";
  PluginLoader L;
  L.prepend_path(dir("noentry"));
  const std::string m = plugin_error([&] { L.get(PluginKind::Pattern, "test-noentry"); });
  CHECK_THAT(m, Contains(file));
  CHECK_THAT(m, Contains("not an OriStudio plugin"));
  CHECK_THAT(m, Contains("no .note.oristudio section"));
  CHECK_THAT(m, Contains("oristudio_add_plugin"));
  CHECK_THAT(m, Contains("not loaded (none of its code ran)"));
  CHECK(L.libraries_loaded() == 0);
}

namespace {
std::string marker(const std::string& c) { return dir(c) + "/constructor-ran"; }
bool exists(const std::string& f) { return access(f.c_str(), F_OK) == 0; }
std::string file_bytes(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("a library refused for its API version or for having no manifest runs none of its code", "[loader]") {
  EnvGuard env;
  for (const char* c : {"ctor", "ctor-badver", "noentry"}) unlink(marker(c).c_str());
  // Control: the same source at this API version loads, and loading runs its static constructor.
  {
    PluginLoader L;
    L.prepend_path(dir("ctor"));
    CHECK(L.get(PluginKind::Pattern, "test-ctor").library == dir("ctor") + "/ori-test-ctor.so");
    CHECK(exists(marker("ctor")));
  }
  PluginLoader L;
  L.prepend_path(dir("ctor-badver"));
  L.prepend_path(dir("noentry"));
  const std::string v = plugin_error([&] { L.get(PluginKind::Pattern, "test-ctor-badver"); });
  CHECK_THAT(v, Contains(dir("ctor-badver") + "/ori-test-ctor-badver.so") && Contains("version 999"));
  CHECK_THAT(v, Contains("not loaded (none of its code ran)"));
  const std::string n = plugin_error([&] { L.get(PluginKind::Pattern, "test-noentry"); });
  CHECK_THAT(n, Contains("not an OriStudio plugin"));
  // `oristudio plugins` (load_all) refuses them the same way.
  std::vector<std::string> errors;
  L.load_all(&errors);
  for (const char* f : {"ctor-badver/ori-test-ctor-badver.so", "noentry/ori-test-noentry.so"}) {
    bool reported = false;
    for (const auto& e : errors)
      reported |= e.find(dir(f)) != std::string::npos && e.find("not loaded") != std::string::npos;
    CHECK(reported);
  }
  CHECK_FALSE(exists(marker("ctor-badver")));
  CHECK_FALSE(exists(marker("noentry")));
}

TEST_CASE("the manifest is read from the file: API version and every plugin with its kind", "[loader]") {
  const PluginManifest good = read_plugin_manifest(dir("good") + "/ori-test-good.so");
  CHECK(good.api_version == ORISTUDIO_API_VERSION);
  REQUIRE(good.plugins.size() == 1);
  CHECK(good.plugins[0] == std::make_pair(PluginKind::Pattern, std::string("test-good")));
  const PluginManifest other = read_plugin_manifest(dir("good") + "/ori-test-other.so");
  REQUIRE(other.plugins.size() == 1);
  CHECK(other.plugins[0] == std::make_pair(PluginKind::BarLaw, std::string("test-other")));
  const PluginManifest dup = read_plugin_manifest(dir("dup-a") + "/ori-test-dupa.so");
  CHECK(dup.plugins.size() == 2);
  CHECK(read_plugin_manifest(dir("badver") + "/ori-test-badver.so").api_version == 999);
  // The same from the bytes; cut short anywhere, it is refused with the file's name, never read past its end.
  const std::string bytes = file_bytes(dir("good") + "/ori-test-good.so");
  CHECK(parse_plugin_manifest(bytes, "x.so").plugins == good.plugins);
  for (size_t cut : {size_t(0), size_t(3), size_t(63), size_t(64), bytes.size() / 2, bytes.size() - 1}) {
    INFO("cut at " << cut);
    const std::string m = plugin_error([&] { parse_plugin_manifest(bytes.substr(0, cut), "cut.so"); });
    CHECK_THAT(m, Contains("cut.so") && Contains("not loaded"));
  }
}

TEST_CASE("a library is checked against the plugin asked for before it is opened", "[loader]") {
  EnvGuard env;
  PluginLoader L;
  L.prepend_path(dir("good"));
  // Wrong kind: refused from the manifest, the library stays closed.
  const std::string m = plugin_error([&] { L.get(PluginKind::Objective, "test-good"); });
  CHECK_THAT(m, Contains("is a pattern plugin") && Contains("not loaded"));
  CHECK(L.libraries_loaded() == 0);
}

TEST_CASE("a missing plugin: the search path, `oristudio plugins` and a near name", "[loader]") {
  EnvGuard env;
  PluginLoader L;
  L.prepend_path(dir("good"));
  const std::string m = plugin_error([&] { L.get(PluginKind::Pattern, "test-goood"); });
  CHECK_THAT(m, Contains("no pattern plugin named 'test-goood'"));
  CHECK_THAT(m, Contains("did you mean 'test-good'"));
  CHECK_THAT(m, Contains("ori-test-goood.so"));
  for (const auto& d : L.search_path()) CHECK_THAT(m, Contains(d));
  CHECK_THAT(m, Contains("oristudio plugins"));
  CHECK_THAT(m, Contains("ORISTUDIO_PLUGIN_PATH"));
  CHECK(L.libraries_loaded() == 0);

  // Nothing close: no suggestion.
  const std::string far = plugin_error([&] { L.get(PluginKind::Objective, "qqqqqqqqqqqqqqqq"); });
  CHECK_THAT(far, Contains("no objective plugin named 'qqqqqqqqqqqqqqqq'"));
  CHECK_THAT(far, !Contains("did you mean"));
  // Built-in names are suggested too.
  const std::string builtin = plugin_error([&] { L.get(PluginKind::BarLaw, "linear-barr"); });
  CHECK_THAT(builtin, Contains("did you mean 'linear-bar'"));
}

TEST_CASE("a library named after no plugin it declares says so from its manifest, suggesting no name", "[loader]") {
  EnvGuard env;
  PluginLoader L;
  L.prepend_path(dir("misnamed"));
  const std::string m = plugin_error([&] { L.get(PluginKind::BarLaw, "test-misnamed"); });
  CHECK_THAT(m, Contains(dir("misnamed") +
                         "/ori-test-misnamed.so is named for plugin 'test-misnamed' but does not declare it"));
  CHECK_THAT(m, Contains("it declares test-other"));
  CHECK_THAT(m, Contains("it was not loaded"));
  CHECK_THAT(m, !Contains("did you mean 'test-misnamed'"));
}

TEST_CASE("a plugin of the wrong kind is refused, naming both kinds and the library", "[loader]") {
  EnvGuard env;
  PluginLoader L;
  L.prepend_path(dir("good"));
  const std::string m = plugin_error([&] { L.get(PluginKind::BarLaw, "test-good"); });
  CHECK_THAT(m, Contains("'test-good'"));
  CHECK_THAT(m, Contains(dir("good") + "/ori-test-good.so"));
  CHECK_THAT(m, Contains("is a pattern plugin"));
  CHECK_THAT(m, Contains("bar-law"));
  const std::string m2 = plugin_error([&] { L.make_objective("test-other", ParamSet()); });
  CHECK_THAT(m2, Contains("is a bar-law plugin") && Contains("objective"));
  // The right kind still works afterwards.
  CHECK(L.get(PluginKind::Pattern, "test-good").entry.kind == PluginKind::Pattern);
}

TEST_CASE("ORISTUDIO_PLUGIN_PATH is read when the loader is constructed, before the default folders", "[loader]") {
  const std::string value = dir("good") + "::" + dir("badver") + ":";
  EnvGuard env(value.c_str());
  PluginLoader L;
  const auto& path = L.search_path();
  REQUIRE(path.size() >= 2);
  CHECK(path[0] == dir("good"));
  CHECK(path[1] == dir("badver"));
  CHECK(std::count(path.begin(), path.end(), std::string()) == 0);  // empty entries are skipped
  const auto defaults = default_plugin_dirs();
  REQUIRE(path.size() == 2 + defaults.size());
  CHECK(std::equal(defaults.begin(), defaults.end(), path.begin() + 2));
  CHECK(L.get(PluginKind::Pattern, "test-good").library == dir("good") + "/ori-test-good.so");
  CHECK(L.exists("test-badver"));

  // Changing the variable later does not change an existing loader.
  setenv("ORISTUDIO_PLUGIN_PATH", dir("dup-a").c_str(), 1);
  CHECK(L.search_path()[0] == dir("good"));
  PluginLoader L2;
  CHECK(L2.search_path()[0] == dir("dup-a"));
}

TEST_CASE("prepend_path puts workflow folders first, once", "[loader]") {
  EnvGuard env(dir("badver").c_str());
  PluginLoader L;
  const size_t n0 = L.search_path().size();
  L.prepend_path(dir("good"));
  CHECK(L.search_path().size() == n0 + 1);
  CHECK(L.search_path()[0] == dir("good"));
  CHECK(L.search_path()[1] == dir("badver"));
  L.prepend_path(dir("good"));  // already there: not added twice
  CHECK(L.search_path().size() == n0 + 1);
  L.prepend_path(dir("same-a"));
  CHECK(L.search_path()[0] == dir("same-a"));
  CHECK(L.search_path()[1] == dir("good"));
  CHECK(L.get(PluginKind::Pattern, "test-same").library == dir("same-a") + "/ori-test-same.so");
}

TEST_CASE("the build tree's plugin folder is on the default path of build-tree executables", "[loader]") {
  EnvGuard env;
  const auto defaults = default_plugin_dirs();
  REQUIRE(defaults.size() == 1);  // never both the build tree and an installed folder
  CHECK(defaults[0] == std::string(ORISTUDIO_BINARY_DIR) + "/plugins");
  PluginLoader L;
  CHECK(L.search_path() == defaults);
  for (const char* n : {"one-crease", "linear-bar", "linear-spring", "stored-energy"}) CHECK(L.exists(n));
  const LoadedPlugin& lp = L.get(PluginKind::Pattern, "one-crease");
  CHECK(lp.library == defaults[0] + "/ori-one-crease.so");
  CHECK(L.libraries_loaded() == 1);
  CHECK(L.get(PluginKind::BarLaw, "linear-bar").entry.kind == PluginKind::BarLaw);
  CHECK(L.get(PluginKind::SpringLaw, "linear-spring").entry.kind == PluginKind::SpringLaw);
  CHECK(L.get(PluginKind::Objective, "stored-energy").entry.kind == PluginKind::Objective);
  CHECK(L.libraries_loaded() == 4);
}

TEST_CASE("load_all opens every library of the path and returns every plugin", "[loader]") {
  EnvGuard env;
  PluginLoader L;
  L.prepend_path(dir("good"));
  std::vector<std::string> errors;
  const auto all = L.load_all(&errors);
  for (const auto& e : errors) {
    WARN(e);  // other libraries of the build tree are not this test's business, ours must load
    CHECK(e.find(dir("good")) == std::string::npos);
  }
  std::vector<std::string> names;
  for (const auto* p : all) names.push_back(p->entry.name);
  for (const char* n : {"test-good", "test-other", "one-crease", "linear-bar", "linear-spring", "stored-energy"})
    CHECK(contains(names, n));
  CHECK(L.libraries_loaded() == static_cast<int>(L.available_names().size()));
}
