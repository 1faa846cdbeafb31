# libFuzzer harnesses (ORISTUDIO_FUZZ=ON, clang only): one executable per file reader the studio
# has, run by scripts/fuzz.sh (docs/reliability.md, "Fuzzing"):
#   fuzz_workflow         workflow YAML + validation (studio's load_workflow, real plugin loader)
#   fuzz_fold, fuzz_svg, fuzz_obj   the fold-file, svg-file, obj-file importer plugins
#   fuzz_plugin_manifest  the ELF manifest reader the loader runs on every plugin library
# In every build with tests (any compiler), each harness is also linked with replay_main.cpp
# into <harness>-replay, and the test fuzz:<harness> replays its seeds and every input in
# fuzz/regressions/<harness>/ (the inputs that once broke a reader) through it.
if(ORISTUDIO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ORISTUDIO_FUZZ needs clang's libFuzzer: configure with -DCMAKE_C_COMPILER=clang "
                        "-DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh does)")
  endif()

  # Coverage feedback from the code the harnesses drive: the studio, the importers and every
  # plugin. The rest of the core is left uninstrumented (its solvers dominate the test suite's
  # time when the same build runs it under the sanitizers; scripts/sanitize.sh).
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
  # ... and, of the core, the one file a harness is about: the manifest reader.
  set_source_files_properties("${CMAKE_SOURCE_DIR}/core/src/plugin/plugin_manifest.cpp"
    DIRECTORY "${CMAKE_SOURCE_DIR}/core" PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

add_library(oristudio_fuzz_support STATIC fuzz_support.cpp)
target_compile_definitions(oristudio_fuzz_support PRIVATE ORISTUDIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(ORISTUDIO_FUZZ)
  target_compile_options(oristudio_fuzz_support PRIVATE -fsanitize=fuzzer-no-link)
endif()

# SEEDS: the folders (or files) of inputs the replay test runs besides fuzz/seeds/<name>/ and
# fuzz/regressions/<name>/; scripts/fuzz.sh starts libFuzzer from the same ones.
function(oristudio_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;DEFINITIONS;DEPENDS;SEEDS" ${ARGN})
  set(_exes)
  if(ORISTUDIO_FUZZ)
    add_executable(${name} ${F_SOURCES})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND _exes ${name})
  endif()
  if(ORISTUDIO_BUILD_TESTS)
    add_executable(${name}-replay ${F_SOURCES} replay_main.cpp)
    list(APPEND _exes ${name}-replay)
    add_test(NAME fuzz:${name} COMMAND ${name}-replay ${F_SEEDS}
             "${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}" "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
    set_tests_properties(fuzz:${name} PROPERTIES LABELS "fuzz;sanitize" TIMEOUT 600)
  endif()
  if(TARGET oristudio_sanitize_subset)
    add_dependencies(oristudio_sanitize_subset ${_exes})
  endif()
  foreach(_e ${_exes})
    target_link_libraries(${_e} PRIVATE oristudio_fuzz_support ${F_LIBS})
    target_compile_definitions(${_e} PRIVATE ${F_DEFINITIONS})
    # The harnesses load the build tree's plugins: build them first.
    if(F_DEPENDS)
      add_dependencies(${_e} ${F_DEPENDS})
    endif()
  endforeach()
endfunction()

get_property(_pattern_targets DIRECTORY "${CMAKE_SOURCE_DIR}/patterns" PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER _pattern_targets INCLUDE REGEX "^ori-")
get_property(_plugin_targets DIRECTORY "${CMAKE_SOURCE_DIR}/plugins" PROPERTY BUILDSYSTEM_TARGETS)
list(FILTER _plugin_targets INCLUDE REGEX "^ori-")

oristudio_fuzzer(fuzz_workflow SOURCES fuzz_workflow.cpp LIBS oristudio_studio
  DEPENDS ${_pattern_targets} ${_plugin_targets}
  SEEDS "${CMAKE_SOURCE_DIR}/workflows" "${CMAKE_SOURCE_DIR}/tests/data/workflows")
foreach(_imp fold:fold-file:.fold svg:svg-file:.svg obj:obj-file:.obj)
  string(REPLACE ":" ";" _f "${_imp}")
  list(GET _f 0 _short)
  list(GET _f 1 _plugin)
  list(GET _f 2 _suffix)
  oristudio_fuzzer(fuzz_${_short} SOURCES fuzz_import.cpp LIBS oristudio_core_internal
    DEFINITIONS FUZZ_PATTERN="${_plugin}" FUZZ_SUFFIX="${_suffix}"
    DEPENDS ori-${_plugin} ori-linear-bar ori-linear-spring
    SEEDS "${CMAKE_SOURCE_DIR}/tests/data/${_short}")
endforeach()
# Seeds: the small plugin libraries of the loader tests (a good one, a bad version, a non-plugin,
# a text file named .so; tests/unit/core/plugin/CMakeLists.txt).
set(_manifest_seeds)
foreach(_dir good badver noentry broken)
  list(APPEND _manifest_seeds "${CMAKE_BINARY_DIR}/test-plugins/${_dir}")
endforeach()
set(_manifest_deps)
foreach(_t ori-test-good ori-test-badver ori-test-noentry)
  if(TARGET ${_t})
    list(APPEND _manifest_deps ${_t})
  endif()
endforeach()
oristudio_fuzzer(fuzz_plugin_manifest SOURCES fuzz_plugin_manifest.cpp LIBS oristudio_core_internal
  DEPENDS ${_manifest_deps} SEEDS ${_manifest_seeds})
