# core/src/plugin: the plugin loader and the manifest read before dlopen.
target_sources(oristudio_core PRIVATE
  plugin_loader.cpp
  plugin_manifest.cpp
)
