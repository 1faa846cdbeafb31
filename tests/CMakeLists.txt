# Test suite: Catch2 v2 executables by kind (unit/ mirroring the source tree, regression/, cli/),
# registered with ctest and labelled with their kind.
find_package(Catch2 REQUIRED)
include(Catch)

# MERLIN reference outputs (copied from shared/reference/merlin so the repo is self-contained).
set(ORISTUDIO_REFERENCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_library(oristudio_test_main OBJECT support/test_main.cpp)
target_link_libraries(oristudio_test_main PUBLIC Catch2::Catch2)

# The sanitizer subset CI builds and runs under ASan + UBSan (scripts/sanitize.sh --subset,
# docs/reliability.md "Sanitizers"): the test executables given SANITIZE below (their tests carry
# the ctest label `sanitize`), the fuzz harnesses and their replays (fuzz/CMakeLists.txt), the
# CLI and every plugin library (the tests load them from the build tree).
add_custom_target(oristudio_sanitize_subset)

# oristudio_test_executable(name KIND kind [SANITIZE] SOURCES ... LIBS ...): one Catch2 executable,
# each case its own ctest entry "<name>:<case>" labelled with its kind (unit, regression, cli,
# render; README "Tests by kind") and, with SANITIZE, `sanitize` (the subset CI runs under the
# sanitizers). tests/ is on the include path ("support/cli_util.h").
function(oristudio_test_executable name)
  cmake_parse_arguments(T "SANITIZE" "KIND" "SOURCES;LIBS" ${ARGN})
  if(NOT T_KIND)
    message(FATAL_ERROR "oristudio_test_executable(${name}): KIND unit|regression|cli|render is required")
  endif()
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:oristudio_test_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${T_LIBS})
  target_include_directories(${name} PRIVATE ${ORISTUDIO_TESTS_DIR})
  target_compile_definitions(${name} PRIVATE
    ORISTUDIO_REFERENCE_DIR="${ORISTUDIO_REFERENCE_DIR}"
    ORISTUDIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ORISTUDIO_BINARY_DIR="${CMAKE_BINARY_DIR}"
    ORISTUDIO_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
    ORISTUDIO_CLI="$<TARGET_FILE:oristudio>")
  set(_labels ${T_KIND})
  if(T_SANITIZE)
    list(APPEND _labels sanitize)
    add_dependencies(oristudio_sanitize_subset ${name})
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}:" TEST_LIST ${name}_TESTS PROPERTIES TIMEOUT 600)
  # The labels are set by a file ctest reads after the discovered tests: catch_discover_tests'
  # PROPERTIES cannot carry a list (two labels would be read as a label and a property).
  set(_labels_file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${_labels_file}" "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${_labels}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_labels_file}")
endfunction()
set(ORISTUDIO_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# unit/core: mechanics, solvers, adjoint, mirroring core/src's folders (the loader's tests in
# unit/core/plugin build their own plugin libraries, below).
file(GLOB_RECURSE _core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/core/*_test.cpp")
list(FILTER _core_tests EXCLUDE REGEX "/unit/core/plugin/")
oristudio_test_executable(core_tests KIND unit SANITIZE SOURCES ${_core_tests} LIBS oristudio_core_internal)

# unit/plugins, unit/patterns: built-in plugin sources compiled into the test, found through
# their registry.
file(GLOB _plugin_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/plugins/*_test.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/unit/patterns/*_test.cpp")
file(GLOB_RECURSE _plugin_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/plugins/*.cpp" "${CMAKE_SOURCE_DIR}/patterns/*.cpp")
# The importers' shared sources come from their library (patterns/CMakeLists.txt).
find_package(tinyobjloader REQUIRED)
foreach(_src IN ITEMS import_file.cpp face_sheet.cpp svg_reader.cpp crease_graph.cpp)
  list(REMOVE_ITEM _plugin_sources "${CMAKE_SOURCE_DIR}/patterns/${_src}")
endforeach()
oristudio_test_executable(plugin_tests KIND unit SANITIZE SOURCES ${_plugin_tests} ${_plugin_sources}
  LIBS oristudio_core_internal oristudio_import tinyobjloader::tinyobjloader_double nlohmann_json::nlohmann_json)

# unit/studio: the studio's parts through its library, mirroring studio/'s folders.
file(GLOB_RECURSE _studio_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/unit/studio/*_test.cpp")
oristudio_test_executable(studio_tests KIND unit SOURCES ${_studio_tests} LIBS oristudio_studio)
add_dependencies(studio_tests oristudio)

# regression/: the paper's, MERLIN's, the generators' and the extremes' reproductions, workflows
# run through the library exactly as a user runs them.
file(GLOB _regression_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/regression/*_test.cpp")
oristudio_test_executable(regression_tests KIND regression SANITIZE SOURCES ${_regression_tests} LIBS oristudio_studio)
add_dependencies(regression_tests oristudio)
add_subdirectory(regression/extremes)

# cli/: the oristudio executable as a user runs it: errors, the output folder, resume, sweeps.
file(GLOB _cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp")
oristudio_test_executable(cli_tests KIND cli SOURCES ${_cli_tests} LIBS oristudio_studio)
add_dependencies(cli_tests oristudio)
# The ensemble tests run the CLI under mpirun with 1, 2 and 3 ranks when the build has MPI.
if(ORISTUDIO_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(cli_tests PRIVATE ORISTUDIO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

if(TARGET oristudio_render)
  add_subdirectory(unit/render)
endif()
add_subdirectory(unit/core/plugin)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/example/CMakeLists.txt")
  add_subdirectory(example)
endif()
# The subset's tests run the CLI and load the build tree's plugins.
add_dependencies(oristudio_sanitize_subset oristudio)
foreach(_dir plugins patterns)
  get_property(_targets DIRECTORY "${CMAKE_SOURCE_DIR}/${_dir}" PROPERTY BUILDSYSTEM_TARGETS)
  list(FILTER _targets INCLUDE REGEX "^ori-")
  if(_targets)
    add_dependencies(oristudio_sanitize_subset ${_targets})
  endif()
endforeach()

# Layers (docs/architecture.md): the include rules hold on the source tree, and the checker finds
# the violations planted in tests/arch/bad (so it can fail).
add_test(NAME arch:layers COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/layers.sh" "${CMAKE_SOURCE_DIR}")
add_test(NAME arch:layers-finds-violations
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/layers.sh" "${CMAKE_CURRENT_SOURCE_DIR}/arch/bad")
set_tests_properties(arch:layers-finds-violations PROPERTIES
  PASS_REGULAR_EXPRESSION "core/src/bad.cpp:1:#include <vtkActor.h>: core/.*core/src/base/up.cpp:3:#include \"path/solver.h\": core/src/base/ may include only the folders below it \\(none\\).*studio/workflow/up.cpp:3:#include \"run/run.h\": studio/workflow/ may include only the folders below it \\(common\\).*plugins/bad.cpp:1:#include \"../core/src/path/newton.h\": a plugin.*plugins/bad.cpp:2:#include \"path/solver.h\": a plugin.*examples/bad.cpp:1:#include \"base/text.h\": a plugin")

# Plugin headers (docs/plugins.md, "What a plugin includes"): each kind's header compiles with the
# public include folder alone and pulls in only its kind (no Eigen/Sparse); the checker finds the
# violations planted in tests/arch/bad/include.
add_test(NAME arch:plugin-headers
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/plugin_headers.sh" "${CMAKE_CXX_COMPILER}")
add_test(NAME arch:plugin-headers-finds-violations
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/plugin_headers.sh" "${CMAKE_CXX_COMPILER}"
                 "-I${CMAKE_CURRENT_SOURCE_DIR}/arch/bad/include")
set_tests_properties(arch:plugin-headers-finds-violations PROPERTIES
  PASS_REGULAR_EXPRESSION "oristudio/pattern_plugin.h: pulls in Eigen/Sparse\noristudio/pattern_plugin.h: pulls in a law or objective header")

# Sizes (docs/architecture.md): files <= 600 lines and functions <= 150 lines in core/, studio/,
# render/, patterns/; the checker finds the function and the file planted in tests/arch/bad (thresholds 40/12).
add_test(NAME arch:sizes COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/sizes.sh" "${CMAKE_SOURCE_DIR}")
add_test(NAME arch:sizes-finds-violations
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/sizes.sh" "${CMAKE_CURRENT_SOURCE_DIR}/arch/bad" 40 12)
set_tests_properties(arch:sizes-finds-violations PROPERTIES
  PASS_REGULAR_EXPRESSION "studio/sizes.cpp:22: function \\(13 lines\\) int long_function\\(int x\\): more than 12 lines\nstudio/sizes.cpp:1: file \\(43 lines\\)")

# Layout (docs/architecture.md): every tracked C++ file is clang-formatted; the checker finds the
# unformatted file planted in tests/arch/bad/format.
add_test(NAME arch:format COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/format.sh" "${CMAKE_SOURCE_DIR}")
set_tests_properties(arch:format PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME arch:format-finds-violations
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/format.sh" "${CMAKE_SOURCE_DIR}" tests/arch/bad/format/unformatted.cpp)
set_tests_properties(arch:format-finds-violations PROPERTIES
  PASS_REGULAR_EXPRESSION "tests/arch/bad/format/unformatted.cpp: not clang-formatted")
