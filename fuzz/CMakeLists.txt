# libFuzzer harnesses (ORISTUDIO_FUZZ=ON, clang only): one executable per file reader the studio
# has, run by scripts/fuzz.sh (docs/reliability.md, "Fuzzing"):
#   fuzz_workflow         workflow YAML + validation (studio's load_workflow, real plugin loader)
#   fuzz_fold, fuzz_svg, fuzz_obj   the fold-file, svg-file, obj-file importer plugins
#   fuzz_plugin_manifest  the ELF manifest reader the loader runs on every plugin library
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORISTUDIO_FUZZ needs clang's libFuzzer: configure with -DCMAKE_C_COMPILER=clang "
                      "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
endif()

# Coverage feedback from the code the harnesses drive: the studio, the importers and every
# plugin. The core is left uninstrumented (its solvers dominate the test suite's time when the
# same build runs it under the sanitizers; scripts/sanitize.sh).
foreach(_dir studio patterns plugins)
  if(EXISTS "${CMAKE_SOURCE_DIR}/${_dir}/CMakeLists.txt")
    get_property(_targets DIRECTORY "${CMAKE_SOURCE_DIR}/${_dir}" PROPERTY BUILDSYSTEM_TARGETS)
    foreach(_t ${_targets})
      get_target_property(_type ${_t} TYPE)
      if(_type MATCHES "LIBRARY|EXECUTABLE")
        target_compile_options(${_t} PRIVATE -fsanitize=fuzzer-no-link)
      endif()
    endforeach()
  endif()
endforeach()

add_library(oristudio_fuzz_support STATIC fuzz_support.cpp)
target_compile_definitions(oristudio_fuzz_support PRIVATE ORISTUDIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(oristudio_fuzz_support PRIVATE -fsanitize=fuzzer-no-link)

function(oristudio_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;DEFINITIONS;DEPENDS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE oristudio_fuzz_support ${F_LIBS})
  target_compile_definitions(${name} PRIVATE ${F_DEFINITIONS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # The harnesses load the build tree's plugins: build them first.
  if(F_DEPENDS)
    add_dependencies(${name} ${F_DEPENDS})
  endif()
endfunction()

get_property(_pattern_targets DIRECTORY "${CMAKE_SOURCE_DIR}/patterns" PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER _pattern_targets INCLUDE REGEX "^ori-")
get_property(_plugin_targets DIRECTORY "${CMAKE_SOURCE_DIR}/plugins" PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER _plugin_targets INCLUDE REGEX "^ori-")

oristudio_fuzzer(fuzz_workflow SOURCES fuzz_workflow.cpp LIBS oristudio_studio
  DEPENDS ${_pattern_targets} ${_plugin_targets})
foreach(_imp fold:fold-file:.fold svg:svg-file:.svg obj:obj-file:.obj)
  string(REPLACE ":" ";" _f "${_imp}")
  list(GET _f 0 _short)
  list(GET _f 1 _plugin)
  list(GET _f 2 _suffix)
  oristudio_fuzzer(fuzz_${_short} SOURCES fuzz_import.cpp LIBS oristudio_core_internal
    DEFINITIONS FUZZ_PATTERN="${_plugin}" FUZZ_SUFFIX="${_suffix}"
    DEPENDS ori-${_plugin} ori-linear-bar ori-linear-spring)
endforeach()
oristudio_fuzzer(fuzz_plugin_manifest SOURCES fuzz_plugin_manifest.cpp LIBS oristudio_core_internal)
