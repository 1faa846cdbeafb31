# VTK render layer: VTU/PVD series, off-screen PNG snapshots and plots.
# VTK stays a private dependency: the public header only speaks Eigen and the standard library.
include(GNUInstallDirs)

# Debian's VTK config references MPI::MPI_C; without this find_package(VTK) fails.
find_package(MPI QUIET COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonExecutionModel
  IOXML
  IOImage
  RenderingCore
  RenderingOpenGL2
  RenderingAnnotation
  RenderingFreeType
  RenderingContext2D
  RenderingContextOpenGL2
  ChartsCore)

add_library(oristudio_render SHARED
  src/frame_check.cpp
  src/vtu.cpp
  src/offscreen.cpp
  src/camera.cpp
  src/sequence.cpp
  src/snapshot.cpp
  src/plot.cpp
  src/display.cpp)
add_library(OriStudio::render ALIAS oristudio_render)
target_include_directories(oristudio_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(oristudio_render PUBLIC cxx_std_17)
# The core only for its atomic file writer (oristudio/atomic_file.h), shared with the studio.
target_link_libraries(oristudio_render PUBLIC Eigen3::Eigen PRIVATE oristudio_core_internal ${VTK_LIBRARIES})
# Registers the OpenGL2 / FreeType / context-device object factories; without it
# vtkRenderWindow::New() returns nullptr and text and charts do not draw.
vtk_module_autoinit(TARGETS oristudio_render MODULES ${VTK_LIBRARIES})

install(TARGETS oristudio_render LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
