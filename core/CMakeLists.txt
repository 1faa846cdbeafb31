# The core: mechanics, solvers, optimization and the plugin API. Knows nothing of VTK, YAML or the CLI.
find_package(NLopt REQUIRED)
# Every core/src/*.cpp is part of the core; ORISTUDIO_CORE_EXTRA_SOURCES adds more (development only).
file(GLOB _core_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
list(APPEND _core_src ${ORISTUDIO_CORE_EXTRA_SOURCES})

add_library(oristudio_core SHARED ${_core_src})
add_library(OriStudio::core ALIAS oristudio_core)
set_target_properties(oristudio_core PROPERTIES OUTPUT_NAME oristudio_core EXPORT_NAME core)
target_include_directories(oristudio_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(oristudio_core PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(oristudio_core PRIVATE
  ORISTUDIO_BUILD_PLUGIN_DIR="${ORISTUDIO_BUILD_PLUGIN_DIR}"
  ORISTUDIO_BUILD_ROOT="${CMAKE_BINARY_DIR}"
  ORISTUDIO_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${ORISTUDIO_PLUGIN_INSTALL_DIR}")
# SuiteSparse CHOLMOD (optional): supernodal sparse Cholesky for large tangents. Debian 12's
# SuiteSparse 5.x ships no CMake config, so look for the header and the library directly.
option(ORISTUDIO_USE_CHOLMOD "Use SuiteSparse CHOLMOD for large sparse factorizations when found" ON)
if(ORISTUDIO_USE_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "CHOLMOD found: ${CHOLMOD_LIBRARY} (headers ${CHOLMOD_INCLUDE_DIR})")
    target_include_directories(oristudio_core PRIVATE ${CHOLMOD_INCLUDE_DIR})
    target_link_libraries(oristudio_core PRIVATE ${CHOLMOD_LIBRARY})
    if(SUITESPARSE_CONFIG_LIBRARY)
      target_link_libraries(oristudio_core PRIVATE ${SUITESPARSE_CONFIG_LIBRARY})
    endif()
    target_compile_definitions(oristudio_core PRIVATE ORISTUDIO_HAVE_CHOLMOD=1)
  else()
    message(STATUS "CHOLMOD not found (install libsuitesparse-dev): large systems use Eigen's SimplicialLDLT")
  endif()
else()
  message(STATUS "CHOLMOD disabled (ORISTUDIO_USE_CHOLMOD=OFF): large systems use Eigen's SimplicialLDLT")
endif()

install(TARGETS oristudio_core EXPORT OriStudioTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/oristudio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
