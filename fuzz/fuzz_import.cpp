// libFuzzer harness for one importer pattern plugin, FUZZ_PATTERN (fold-file, svg-file or
// obj-file; fuzz/CMakeLists.txt builds one executable each). The input bytes are written to a
// file and imported as a workflow would: the real plugin library through the real loader, then
// the pattern is triangulated (N4B5 and N5B8) and built into a model with linear laws.
// The contract (docs/import.md, docs/reliability.md): every problem is a std::invalid_argument
// whose message starts with the file's name; an accepted file gives finite coordinates and a
// pattern the core accepts or refuses with std::invalid_argument. Anything else aborts.
// Options vary with the input's size: bit 0 sets rest_angles = fold-angle, (size / 2) % 3 picks
// frame -1, 0 or 1, where the plugin has those parameters.
#include "model/model_builder.h"
#include <oristudio/plugin_loader.h>

#include <memory>
#include <typeinfo>

#include "fuzz_support.h"

using namespace oristudio;

namespace {
PluginLoader* loader = nullptr;
std::string input_file;
std::map<std::string, FamilyLaw> laws;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  loader = new PluginLoader();  // the build tree's plugins; kept for the whole run
  // Loaded now, so that libFuzzer sees the plugin's coverage from the first input on.
  loader->get(PluginKind::Pattern, FUZZ_PATTERN);
  ParamSet k;  // the laws' stiffness is required (no default); its value does not matter here
  k.set("k", 1.0);
  std::shared_ptr<const BarLaw> bar(loader->make_bar_law("linear-bar", k).release());
  std::shared_ptr<const SpringLaw> spring(loader->make_spring_law("linear-spring", k).release());
  laws["bar"] = FamilyLaw{"linear-bar", bar, nullptr};
  for (const char* f : {"fold", "bend"}) laws[f] = FamilyLaw{"linear-spring", nullptr, spring};
  input_file = fuzz::scratch_dir() + "/input" FUZZ_SUFFIX;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::write_input(input_file, data, size);
  const ParamSpecList& specs = loader->get(PluginKind::Pattern, FUZZ_PATTERN).params;
  ParamSet p;
  p.set("file", input_file);
  if (specs.find("rest_angles")) p.set("rest_angles", std::string(size % 2 ? "fold-angle" : "geometry"));
  if (specs.find("frame")) p.set("frame", static_cast<long>((size / 2) % 3) - 1);
  Pattern pattern;
  try {
    pattern = loader->make_pattern(FUZZ_PATTERN, p)->generate();
  } catch (const std::invalid_argument& e) {
    fuzz::expect_prefix(e.what(), input_file + ": ");
    return 0;
  } catch (const std::exception& e) {
    fuzz::broken(std::string("the importer threw ") + typeid(e).name() + ", not std::invalid_argument: " + e.what());
  }
  if (!pattern.nodes.allFinite()) fuzz::broken("an accepted file gave a coordinate that is not finite");
  for (PanelScheme scheme : {PanelScheme::N4B5, PanelScheme::N5B8}) {
    ModelOptions options;
    options.panels = scheme;
    try {
      triangulate(pattern, scheme);
      build_model(pattern, laws, options);
    } catch (const std::invalid_argument&) {
      // The core refuses a degenerate pattern with a message naming the element: fine.
    } catch (const std::exception& e) {
      fuzz::broken(std::string("the core threw ") + typeid(e).name() + " on an imported pattern: " + e.what());
    }
  }
  return 0;
}
