// libFuzzer harness for the plugin manifest reader (core/src/plugin/plugin_manifest.cpp), the one file
// reader that runs on every plugin library before it is opened: the input is a would-be
// ori-*.so. The contract: a manifest, or a PluginError naming the file; nothing read outside
// the input (ASan), nothing else thrown.
#include <oristudio/plugin_loader.h>

#include <typeinfo>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const oristudio::PluginManifest m = oristudio::parse_plugin_manifest(bytes, "input.so");
    if (m.plugins.empty()) oristudio::fuzz::broken("a manifest without plugins was accepted");
  } catch (const oristudio::PluginError& e) {
    if (std::string(e.what()).find("input.so") == std::string::npos)
      oristudio::fuzz::broken(std::string("the message does not name the file: ") + e.what());
  } catch (const std::exception& e) {
    oristudio::fuzz::broken(std::string("the manifest reader threw ") + typeid(e).name() + ": " + e.what());
  }
  return 0;
}
