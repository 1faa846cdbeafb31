# Plugin loader tests: real plugin libraries built with oristudio_add_plugin() into separate
# folders under ${CMAKE_BINARY_DIR}/test-plugins/<case>/ (ORISTUDIO_TEST_PLUGIN_DIR in the test).
set(_tp "${CMAKE_BINARY_DIR}/test-plugins")
# The test plugins share the tests' laws (support/test_laws.h).
include_directories(${ORISTUDIO_TESTS_DIR})
set(_p "${CMAKE_CURRENT_SOURCE_DIR}/plugins")

# good/: a valid pattern plugin and, next to it, a bar law that must stay unopened.
oristudio_add_plugin(test-good SOURCES ${_p}/good.cpp OUTPUT_DIRECTORY "${_tp}/good")
oristudio_add_plugin(test-other SOURCES ${_p}/other.cpp OUTPUT_DIRECTORY "${_tp}/good")
# misnamed/: ori-test-misnamed.so declares (and registers) test-other, not test-misnamed.
oristudio_add_plugin(test-misnamed SOURCES ${_p}/other.cpp OUTPUT_DIRECTORY "${_tp}/misnamed")
# badver/: reports API version 999.
oristudio_add_plugin(test-badver SOURCES ${_p}/badver.cpp OUTPUT_DIRECTORY "${_tp}/badver" API_VERSION 999)
# dup-a/, dup-b/: two different libraries that both register the plugin name "test-dup".
oristudio_add_plugin(test-dupa SOURCES ${_p}/dup.cpp OUTPUT_DIRECTORY "${_tp}/dup-a")
target_compile_definitions(ori-test-dupa PRIVATE TEST_DUP_OWN_NAME="test-dupa")
oristudio_add_plugin(test-dupb SOURCES ${_p}/dup.cpp OUTPUT_DIRECTORY "${_tp}/dup-b")
target_compile_definitions(ori-test-dupb PRIVATE TEST_DUP_OWN_NAME="test-dupb")
# same-a/, same-b/: the same file name ori-test-same.so in two folders.
oristudio_add_plugin(test-same SOURCES ${_p}/same.cpp OUTPUT_DIRECTORY "${_tp}/same-a")
add_custom_command(TARGET ori-test-same POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory "${_tp}/same-b"
  COMMAND ${CMAKE_COMMAND} -E copy "$<TARGET_FILE:ori-test-same>" "${_tp}/same-b/ori-test-same.so"
  VERBATIM)
# fragile/: a spring law that breaks above a stiffness (a diverging stage in the CLI tests).
oristudio_add_plugin(test-fragile-spring SOURCES ${_p}/fragile.cpp OUTPUT_DIRECTORY "${_tp}/fragile")
# wrong-gradient/: an objective whose explicit dJ/dX0 is off by a factor (check-gradient refuses it).
oristudio_add_plugin(test-wrong-gradient SOURCES ${_p}/wrong_gradient.cpp OUTPUT_DIRECTORY "${_tp}/wrong-gradient")
# ctor/, ctor-badver/: a plugin whose static constructor writes <folder>/constructor-ran, built
# with this API version and with API version 999 (refused before any of its code runs).
oristudio_add_plugin(test-ctor SOURCES ${_p}/ctor.cpp OUTPUT_DIRECTORY "${_tp}/ctor")
target_compile_definitions(ori-test-ctor PRIVATE TEST_CTOR_NAME="test-ctor" TEST_CTOR_MARKER="${_tp}/ctor/constructor-ran")
oristudio_add_plugin(test-ctor-badver SOURCES ${_p}/ctor.cpp OUTPUT_DIRECTORY "${_tp}/ctor-badver" API_VERSION 999)
target_compile_definitions(ori-test-ctor-badver PRIVATE TEST_CTOR_NAME="test-ctor-badver"
  TEST_CTOR_MARKER="${_tp}/ctor-badver/constructor-ran")
# noentry/: a valid shared library without the OriStudio manifest and entry points, whose static
# constructor writes noentry/constructor-ran.
add_library(ori-test-noentry MODULE ${_p}/noentry.cpp)
set_target_properties(ori-test-noentry PROPERTIES PREFIX "" OUTPUT_NAME "ori-test-noentry"
  LIBRARY_OUTPUT_DIRECTORY "${_tp}/noentry")
target_compile_definitions(ori-test-noentry PRIVATE TEST_CTOR_MARKER="${_tp}/noentry/constructor-ran")
# broken/: ori-broken.so is not an ELF file at all (written at configure time).
file(MAKE_DIRECTORY "${_tp}/broken")
string(REPEAT "this is not a shared library, just garbage text standing in for a corrupt download\n" 8 _garbage)
file(WRITE "${_tp}/broken/ori-broken.so" "${_garbage}")

oristudio_test_executable(loader_tests KIND unit SANITIZE SOURCES loader_test.cpp LIBS oristudio_core_internal)
add_dependencies(loader_tests ori-test-good ori-test-other ori-test-misnamed ori-test-badver ori-test-dupa ori-test-dupb
  ori-test-same ori-test-noentry ori-test-ctor ori-test-ctor-badver)
# The built-in plugins are on the default search path of the test executable (build tree).
foreach(_builtin ori-one-crease ori-linear-bar ori-linear-spring ori-stored-energy)
  if(TARGET ${_builtin})
    add_dependencies(loader_tests ${_builtin})
  endif()
endforeach()
# The studio, regression and CLI tests also use some of these through a workflow's plugin_paths.
foreach(_t studio_tests regression_tests cli_tests extremes_tests)
  if(TARGET ${_t})
    add_dependencies(${_t} ori-test-badver ori-test-good ori-test-fragile-spring ori-test-wrong-gradient)
  endif()
endforeach()
