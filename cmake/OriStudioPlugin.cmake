# oristudio_add_plugin(<name> SOURCES <files...> [OUTPUT_DIRECTORY <dir>] [API_VERSION <n>])
#
# Builds one OriStudio plugin as a shared library named ori-<name>.so. <name> must be the name the
# plugin registers (ORISTUDIO_REGISTER_*), so the loader can find it without opening every library.
# The library links the public core API only, and gets the generated entry points that report the
# API version it was built against.
set(_ORISTUDIO_PLUGIN_CMAKE_DIR "${CMAKE_CURRENT_LIST_DIR}")
function(oristudio_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIRECTORY;API_VERSION" "SOURCES" ${ARGN})
  if(TARGET OriStudio::core)
    set(_core OriStudio::core)
  else()
    set(_core oristudio_core)
  endif()
  set(_entry "${CMAKE_CURRENT_BINARY_DIR}/ori-${name}_entry.cpp")
  configure_file("${_ORISTUDIO_PLUGIN_CMAKE_DIR}/oristudio_plugin_entry.cpp.in" "${_entry}" @ONLY)
  set(_tgt "ori-${name}")
  add_library(${_tgt} MODULE ${P_SOURCES} "${_entry}")
  target_link_libraries(${_tgt} PRIVATE ${_core})
  set_target_properties(${_tgt} PROPERTIES PREFIX "" OUTPUT_NAME "ori-${name}"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(P_API_VERSION)
    target_compile_definitions(${_tgt} PRIVATE ORISTUDIO_PLUGIN_API_VERSION_OVERRIDE=${P_API_VERSION})
  endif()
  if(P_OUTPUT_DIRECTORY)
    set_target_properties(${_tgt} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${P_OUTPUT_DIRECTORY}")
  elseif(DEFINED ORISTUDIO_BUILD_PLUGIN_DIR)
    set_target_properties(${_tgt} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ORISTUDIO_BUILD_PLUGIN_DIR}")
    # Installed into <libdir>/oristudio/plugins: the core is two folders up.
    set_target_properties(${_tgt} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${_tgt} LIBRARY DESTINATION "${ORISTUDIO_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
