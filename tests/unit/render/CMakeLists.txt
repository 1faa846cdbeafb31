# Tests of the VTK render layer; skipped when the render library is not built.
if(NOT TARGET oristudio_render)
  return()
endif()

# The VTK targets imported in render/ are not visible here, so the tests import their own.
find_package(MPI QUIET COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel IOXML IOXMLParser IOImage IOGeometry FiltersCore RenderingCore RenderingOpenGL2)

add_executable(render_tests
  main_test.cpp
  vtu_test.cpp
  snapshot_test.cpp
  sequence_test.cpp
  plot_test.cpp
  display_test.cpp
  atomic_test.cpp
  export_read_test.cpp)
# The exports are the studio's (studio/outputs/export_mesh.h); VTK's readers check them here.
target_link_libraries(render_tests PRIVATE oristudio_render oristudio_studio Catch2::Catch2 ${VTK_LIBRARIES})
# The no-display test asks the vtkRenderWindow factory which implementation it would get.
vtk_module_autoinit(TARGETS render_tests MODULES ${VTK_LIBRARIES})

include(Catch)
# Each case is its own ctest entry, so every rendering case starts (and must stop) its own Xvfb.
catch_discover_tests(render_tests TEST_PREFIX "render." PROPERTIES LABELS render)
