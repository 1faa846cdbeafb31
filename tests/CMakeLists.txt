# Test suite: Catch2 v2 executables mirroring the source layout, registered with ctest.
find_package(Catch2 REQUIRED)
include(Catch)

# MERLIN reference outputs (copied from shared/reference/merlin so the repo is self-contained).
set(ORISTUDIO_REFERENCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_library(oristudio_test_main OBJECT test_main.cpp)
target_link_libraries(oristudio_test_main PUBLIC Catch2::Catch2)

# The sanitizer subset CI builds and runs under ASan + UBSan (scripts/sanitize.sh --subset,
# docs/reliability.md "Sanitizers"): the test executables given SANITIZE below (their tests carry
# the ctest label `sanitize`), the fuzz harnesses and their replays (fuzz/CMakeLists.txt), the
# CLI and every plugin library (the tests load them from the build tree).
add_custom_target(oristudio_sanitize_subset)

# SANITIZE: the executable's tests are in the sanitizer subset (label `sanitize`).
function(oristudio_test_executable name)
  cmake_parse_arguments(T "SANITIZE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:oristudio_test_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    ORISTUDIO_REFERENCE_DIR="${ORISTUDIO_REFERENCE_DIR}"
    ORISTUDIO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ORISTUDIO_BINARY_DIR="${CMAKE_BINARY_DIR}"
    ORISTUDIO_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins"
    ORISTUDIO_CLI="$<TARGET_FILE:oristudio>")
  if(T_SANITIZE)
    catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600 LABELS sanitize)
    add_dependencies(oristudio_sanitize_subset ${name})
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600)
  endif()
endfunction()

# core: mechanics, solvers, adjoint, loader (tests/core/*_test.cpp)
file(GLOB _core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp")
if(_core_tests)
  oristudio_test_executable(core_tests SANITIZE SOURCES ${_core_tests} LIBS oristudio_core_internal)
endif()

# plugins: built-in plugin sources compiled into the test, found through their registry.
file(GLOB _plugin_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/plugins/*_test.cpp")
file(GLOB_RECURSE _plugin_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/plugins/*.cpp" "${CMAKE_SOURCE_DIR}/patterns/*.cpp")
# The importers' shared sources come from their library (patterns/CMakeLists.txt).
find_package(tinyobjloader REQUIRED)
foreach(_src IN ITEMS import_file.cpp face_sheet.cpp svg_reader.cpp crease_graph.cpp)
  list(REMOVE_ITEM _plugin_sources "${CMAKE_SOURCE_DIR}/patterns/${_src}")
endforeach()
if(_plugin_tests)
  oristudio_test_executable(plugin_tests SANITIZE SOURCES ${_plugin_tests} ${_plugin_sources}
    LIBS oristudio_core_internal oristudio_import tinyobjloader::tinyobjloader_double)
endif()

# studio: workflows end to end through the CLI and the library.
file(GLOB _studio_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/studio/*_test.cpp")
if(_studio_tests)
  oristudio_test_executable(studio_tests SOURCES ${_studio_tests} LIBS oristudio_studio)
  add_dependencies(studio_tests oristudio)
  # The ensemble tests run the CLI under mpirun with 1, 2 and 3 ranks when the build has MPI.
  if(ORISTUDIO_HAVE_MPI AND MPIEXEC_EXECUTABLE)
    target_compile_definitions(studio_tests PRIVATE ORISTUDIO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt" AND TARGET oristudio_render)
  add_subdirectory(render)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/loader/CMakeLists.txt")
  add_subdirectory(loader)
endif()
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/example/CMakeLists.txt")
  add_subdirectory(example)
endif()
if(TARGET plugin_tests)
  target_link_libraries(plugin_tests PRIVATE nlohmann_json::nlohmann_json)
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
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/extremes/CMakeLists.txt")
  add_subdirectory(extremes)
endif()

# Layers (docs/architecture.md): the include rules hold on the source tree, and the checker finds
# the violations planted in tests/arch/bad (so it can fail).
add_test(NAME arch:layers COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/layers.sh" "${CMAKE_SOURCE_DIR}")
add_test(NAME arch:layers-finds-violations
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/layers.sh" "${CMAKE_CURRENT_SOURCE_DIR}/arch/bad")
set_tests_properties(arch:layers-finds-violations PROPERTIES
  PASS_REGULAR_EXPRESSION "core/src/bad.cpp:1:#include <vtkActor.h>: core/.*plugins/bad.cpp:1:#include \"../core/src/newton.h\": a plugin.*plugins/bad.cpp:2:#include <oristudio/solver.h>: a plugin.*examples/bad.cpp:1:#include \"oristudio/text.h\": a plugin")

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
# render/; the checker finds the function and the file planted in tests/arch/bad (thresholds 40/12).
add_test(NAME arch:sizes COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/sizes.sh" "${CMAKE_SOURCE_DIR}")
add_test(NAME arch:sizes-finds-violations
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/arch/sizes.sh" "${CMAKE_CURRENT_SOURCE_DIR}/arch/bad" 40 12)
set_tests_properties(arch:sizes-finds-violations PROPERTIES
  PASS_REGULAR_EXPRESSION "studio/sizes.cpp:22: function \\(13 lines\\) int long_function\\(int x\\): more than 12 lines\nstudio/sizes.cpp:1: file \\(43 lines\\)")

