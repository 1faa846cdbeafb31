# Out-of-tree example (examples/pattern-plugin): configure and build it against this build tree's
# exported package (find_package(OriStudio) with OriStudio_DIR=${CMAKE_BINARY_DIR}), then run its
# workflow with the CLI. ctest runs after `cmake --build`; the script checks that the CLI, the core
# and the built-in plugins the workflow needs exist and says so if they do not.
set(_needs $<TARGET_FILE:oristudio_core>)
foreach(_p ori-linear-bar ori-linear-spring ori-stored-energy ori-energy-barrier)
  if(TARGET ${_p})
    list(APPEND _needs $<TARGET_FILE:${_p}>)
  endif()
endforeach()
# oristudio_example_test(NAME FOLDER SCRIPT): ctest example:NAME runs tests/example/SCRIPT on
# examples/FOLDER (arguments: example_common.sh).
function(oristudio_example_test name folder script)
  add_test(NAME example:${name}
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/${script}"
      "$<TARGET_FILE:oristudio>" "${CMAKE_SOURCE_DIR}/examples/${folder}" "${CMAKE_BINARY_DIR}"
      "${CMAKE_BINARY_DIR}/example-${folder}" "${CMAKE_COMMAND}" "${CMAKE_GENERATOR}"
      "${CMAKE_CXX_COMPILER}" "${CMAKE_C_COMPILER}" ${_needs})
  set_tests_properties(example:${name} PROPERTIES TIMEOUT 900 LABELS example)
endfunction()
oristudio_example_test(pattern-plugin pattern-plugin pattern_plugin.sh)
# Out-of-tree objective (examples/objective-plugin): built the same way, its adjoint gradient checked
# by `oristudio check-gradient`, its design run to the known optimum.
oristudio_example_test(objective-plugin objective-plugin objective_plugin.sh)
