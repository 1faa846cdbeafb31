// libFuzzer harness for the workflow loader: the input is a workflow file, loaded and validated
// by studio's load_workflow with the real plugin loader and the build tree's plugins, exactly as
// `oristudio validate FILE` does. Lines of the input that start with "#set " (YAML comments) are
// also applied as --set overrides ("#set key.path=value"), so the override parser is fuzzed too.
// The file is written to <scratch>/workflows/, next to a link to tests/, so relative pattern
// files (../tests/data/...) resolve as they do for the workflows in the source tree.
// The contract (docs/workflow.md, docs/reliability.md): bad input is a WorkflowError whose every
// message starts with "<file>:"; anything else thrown (what `oristudio` reports as an internal
// error, exit 1) aborts, and so does every sanitizer report.
#include <oristudio/plugin_loader.h>

#include <typeinfo>

#include "fuzz_support.h"
#include "workflow/workflow.h"

using namespace oristudio;

namespace {
std::string input_file;

std::vector<std::string> overrides_in(const uint8_t* data, size_t size) {
  std::vector<std::string> out;
  const std::string text(reinterpret_cast<const char*>(data), size);
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    if (text.compare(at, 5, "#set ") == 0) out.push_back(text.substr(at + 5, end - at - 5));
    at = end + 1;
  }
  return out;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // Every plugin of the build tree is loaded once, at the start, so libFuzzer sees their
  // coverage from the first input on; each input then gets a fresh loader (plugin_paths of one
  // input must not leak into the next), which finds the libraries already mapped.
  static PluginLoader all;
  std::vector<std::string> errors;
  all.load_all(&errors);
  input_file = fuzz::scratch_dir() + "/workflows/input.yaml";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::write_input(input_file, data, size);
  PluginLoader loader;
  try {
    studio::load_workflow(input_file, overrides_in(data, size), loader);
  } catch (const studio::WorkflowError& e) {
    if (e.messages().empty()) fuzz::broken("a WorkflowError without a message");
    for (const auto& m : e.messages()) fuzz::expect_prefix(m, input_file + ":");
  } catch (const std::exception& e) {
    fuzz::broken(std::string("load_workflow threw ") + typeid(e).name() + ", not a WorkflowError: " + e.what());
  }
  return 0;
}
