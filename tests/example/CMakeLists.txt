# Out-of-tree example (examples/pattern-plugin): configure and build it against this build tree's
# exported package (find_package(OriStudio) with OriStudio_DIR=${CMAKE_BINARY_DIR}), then run its
# workflow with the CLI. ctest runs after `cmake --build`; the script checks that the CLI, the core
# and the built-in plugins the workflow needs exist and says so if they do not.
set(_example_src "${CMAKE_SOURCE_DIR}/examples/pattern-plugin")
set(_needs $<TARGET_FILE:oristudio_core>)
foreach(_p ori-linear-bar ori-linear-spring ori-stored-energy ori-energy-barrier)
  if(TARGET ${_p})
    list(APPEND _needs $<TARGET_FILE:${_p}>)
  endif()
endforeach()
add_test(NAME example:pattern-plugin
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/build_and_run.sh"
    "$<TARGET_FILE:oristudio>" "${_example_src}" "${CMAKE_BINARY_DIR}"
    "${CMAKE_BINARY_DIR}/example-pattern-plugin" "${CMAKE_COMMAND}" "${CMAKE_GENERATOR}"
    "${CMAKE_CXX_COMPILER}" "${CMAKE_C_COMPILER}" ${_needs})
set_tests_properties(example:pattern-plugin PROPERTIES TIMEOUT 900 LABELS example)
