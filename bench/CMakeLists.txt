# Benchmarks: programs that measure, not tests (not registered with ctest).

# oristudio_bench(TARGET SOURCE [PLUGIN...]): a benchmark on the core's internal target (the
# benchmarks need its private headers), built after the plugins its scenes load from the build
# tree's plugin folder (those that are configured).
function(oristudio_bench target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE oristudio_core_internal CLI11::CLI11)
  foreach(_p ${ARGN})
    if(TARGET ${_p})
      add_dependencies(${target} ${_p})
    endif()
  endforeach()
endfunction()

set(_miura_plugins ori-miura ori-ogden-bar ori-enhanced-linear-spring)
oristudio_bench(oristudio_bench_scaling scaling.cpp ${_miura_plugins})

# Speed against accuracy (docs/speed-accuracy.md); its --short mode is a ctest test.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/speed_accuracy/CMakeLists.txt")
  add_subdirectory(speed_accuracy)
endif()

# Importing ~10 000-segment SVGs with the svg-file pattern (docs/import.md, "Speed").
oristudio_bench(oristudio_bench_svg_import svg_import.cpp ori-svg-file)

# The MERLIN comparison: MERLIN v1's Miura folding path at n x n cells (docs/performance.md).
oristudio_bench(oristudio_bench_merlin merlin_folding.cpp ${_miura_plugins})
# --peak: dgemm through the BLAS CHOLMOD and MUMPS use (libblas.so, Debian's alternative).
find_package(BLAS)
if(BLAS_FOUND)
  target_link_libraries(oristudio_bench_merlin PRIVATE BLAS::BLAS ${CMAKE_DL_LIBS})
  target_compile_definitions(oristudio_bench_merlin PRIVATE ORISTUDIO_BENCH_HAVE_BLAS)
endif()

# Frames per second of the PNG frame writer (docs/outputs.md, "Speed"); its Miura scenes need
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
# (docs/performance.md, "Shape design at scale").
oristudio_bench(oristudio_bench_shape shape_at_scale.cpp ${_miura_plugins} ori-stored-energy ori-energy-barrier)

# Origami Simulator's box-pleat tessellation (bench/data) pushed with stability labels
# (docs/performance.md, "Against MERLIN").
oristudio_bench(oristudio_bench_tessellation tessellation.cpp ori-fold-file ori-ogden-bar ori-enhanced-linear-spring)
target_compile_definitions(oristudio_bench_tessellation PRIVATE ORISTUDIO_BENCH_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
