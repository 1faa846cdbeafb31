# Benchmarks: programs that measure, not tests (not registered with ctest).
add_executable(oristudio_bench_scaling scaling.cpp)
target_link_libraries(oristudio_bench_scaling PRIVATE oristudio_core_internal)
# The scenes load these plugins from the build tree's plugin folder.
foreach(_p ori-miura ori-ogden-bar ori-enhanced-linear-spring)
  if(TARGET ${_p})
    add_dependencies(oristudio_bench_scaling ${_p})
  endif()
endforeach()

# Speed against accuracy (docs/speed-accuracy.md); its --short mode is a ctest test.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/speed_accuracy/CMakeLists.txt")
  add_subdirectory(speed_accuracy)
endif()

# Importing ~10 000-segment SVGs with the svg-file pattern (docs/import.md, "Speed").
add_executable(oristudio_bench_svg_import svg_import.cpp)
target_link_libraries(oristudio_bench_svg_import PRIVATE oristudio_core_internal)
if(TARGET ori-svg-file)
  add_dependencies(oristudio_bench_svg_import ori-svg-file)
endif()

# The MERLIN comparison: MERLIN v1's Miura folding path at n x n cells (docs/performance.md).
add_executable(oristudio_bench_merlin merlin_folding.cpp)
target_link_libraries(oristudio_bench_merlin PRIVATE oristudio_core_internal)
foreach(_p ori-miura ori-ogden-bar ori-enhanced-linear-spring)
  if(TARGET ${_p})
    add_dependencies(oristudio_bench_merlin ${_p})
  endif()
endforeach()

# Frames per second of the PNG frame writer (issue 14, docs/outputs.md); its Miura scenes need
# the same plugins as the MERLIN comparison.
if(TARGET oristudio_render)
  add_executable(oristudio_bench_render render_sequence.cpp)
  target_link_libraries(oristudio_bench_render PRIVATE oristudio_studio)
  get_target_property(_merlin_deps oristudio_bench_merlin MANUALLY_ADDED_DEPENDENCIES)
  if(_merlin_deps)
    add_dependencies(oristudio_bench_render ${_merlin_deps})
  endif()
endif()

# Node-coordinate shape design at scale: the adjoint gradient's cost against a Newton iteration
# (issue 11, docs/performance.md).
add_executable(oristudio_bench_shape shape_at_scale.cpp)
target_link_libraries(oristudio_bench_shape PRIVATE oristudio_core_internal)
foreach(_p ori-miura ori-ogden-bar ori-enhanced-linear-spring ori-stored-energy ori-energy-barrier)
  if(TARGET ${_p})
    add_dependencies(oristudio_bench_shape ${_p})
  endif()
endforeach()
