# studio: wires workflows (YAML) to the core and the render layer; the oristudio CLI.
# A run is a pipeline of steps (run/steps.cpp, run/staged_step.cpp) whose outputs are written by
# one writer per format (outputs/outputs.h); the writers backed by the render layer are compiled only with it.
# The studio's folders, lowest first: a folder may include only the folders before it in this list
# (tests/arch/layers.sh); each folder's CMakeLists.txt adds its sources. main.cpp (the CLI) sits
# above them all.
set(_studio_folders common workflow outputs run ensemble)
add_library(oristudio_studio STATIC)
foreach(_folder ${_studio_folders})
  add_subdirectory(${_folder})
endforeach()
target_include_directories(oristudio_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oristudio_studio PUBLIC oristudio_core_internal yaml-cpp nlohmann_json::nlohmann_json)
if(TARGET oristudio_render)
  target_link_libraries(oristudio_studio PUBLIC oristudio_render)
  target_compile_definitions(oristudio_studio PUBLIC ORISTUDIO_HAVE_RENDER=1)
endif()
# MPI for ensembles (oristudio sweep under mpirun; docs/ensembles.md): optional, on when found.
find_package(MPI QUIET COMPONENTS C)
option(ORISTUDIO_MPI "Run ensembles on MPI ranks (mpirun -n N oristudio sweep) when MPI is found" ON)
if(ORISTUDIO_MPI AND MPI_C_FOUND)
  message(STATUS "MPI found: oristudio sweep runs on MPI ranks under mpirun (${MPIEXEC_EXECUTABLE})")
  target_link_libraries(oristudio_studio PRIVATE MPI::MPI_C)
  set_property(SOURCE ensemble/mpi_session.cpp APPEND PROPERTY COMPILE_DEFINITIONS ORISTUDIO_HAVE_MPI=1)
  set(ORISTUDIO_HAVE_MPI ON PARENT_SCOPE)
else()
  message(STATUS "MPI not used (ORISTUDIO_MPI=OFF or not found): oristudio sweep runs serially")
  set(ORISTUDIO_HAVE_MPI OFF PARENT_SCOPE)
endif()
add_executable(oristudio main.cpp)
target_link_libraries(oristudio PRIVATE oristudio_studio CLI11::CLI11)
install(TARGETS oristudio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
