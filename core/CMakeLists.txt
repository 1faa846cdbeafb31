# The core: mechanics, solvers, optimization and the plugin API. Knows nothing of VTK, YAML or the CLI.
find_package(NLopt REQUIRED)
# The core's folders (docs/architecture.md, "Layers"), lowest first: a folder may include only the
# folders before it in this list (tests/arch/layers.sh). Each folder's CMakeLists.txt adds its
# sources; ORISTUDIO_CORE_EXTRA_SOURCES adds more (development only).
set(ORISTUDIO_CORE_FOLDERS base linalg plugin model path design)
add_library(oristudio_core SHARED ${ORISTUDIO_CORE_EXTRA_SOURCES})
foreach(_folder ${ORISTUDIO_CORE_FOLDERS})
  add_subdirectory(src/${_folder})
endforeach()
add_library(OriStudio::core ALIAS oristudio_core)
set_target_properties(oristudio_core PROPERTIES OUTPUT_NAME oristudio_core EXPORT_NAME core)
target_include_directories(oristudio_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# include/: the public API, what a plugin sees and what is installed (docs/plugins.md).
# src/: the implementation, each folder's private headers beside its sources ("model/model.h"):
# the core's API for the in-tree layers (render, studio, tests, bench, fuzz) through
# oristudio_core_internal; not installed, not on a plugin's include path.
target_include_directories(oristudio_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(oristudio_core PUBLIC Eigen3::Eigen PRIVATE NLopt::nlopt ${CMAKE_DL_LIBS} Threads::Threads)
# A sanitized core calls the sanitizers' run-time, which only an executable's link brings in: a
# consumer of the exported package (examples/pattern-plugin's checker, an installed core) links
# with the same -fsanitize list, or its link fails on undefined __asan_* symbols.
if(ORISTUDIO_SANITIZE)
  target_link_options(oristudio_core INTERFACE -fsanitize=${ORISTUDIO_SANITIZE})
endif()
add_library(oristudio_core_internal INTERFACE)
target_include_directories(oristudio_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(oristudio_core_internal INTERFACE oristudio_core)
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

# MUMPS, sequential (optional): multifrontal LDL' with the inertia, for indefinite tangents of
# large models (Debian: libmumps-seq-dev; docs/performance.md). Without it CHOLMOD's
# simplicial LDL' takes the indefinite matrices.
option(ORISTUDIO_USE_MUMPS "Use sequential MUMPS for large indefinite factorizations when found" ON)
if(ORISTUDIO_USE_MUMPS)
  find_path(MUMPS_INCLUDE_DIR dmumps_c.h)
  find_path(MUMPS_SEQ_INCLUDE_DIR mpi.h PATHS /usr/include/mumps_seq NO_DEFAULT_PATH)
  find_library(DMUMPS_SEQ_LIBRARY dmumps_seq)
  find_library(MUMPS_COMMON_SEQ_LIBRARY mumps_common_seq)
  if(MUMPS_INCLUDE_DIR AND MUMPS_SEQ_INCLUDE_DIR AND DMUMPS_SEQ_LIBRARY AND MUMPS_COMMON_SEQ_LIBRARY)
    message(STATUS "MUMPS (sequential) found: ${DMUMPS_SEQ_LIBRARY}")
    # The sequential MPI stub's mpi.h must come before any MPI installation's.
    target_include_directories(oristudio_core BEFORE PRIVATE ${MUMPS_SEQ_INCLUDE_DIR} ${MUMPS_INCLUDE_DIR})
    target_link_libraries(oristudio_core PRIVATE ${DMUMPS_SEQ_LIBRARY} ${MUMPS_COMMON_SEQ_LIBRARY})
    target_compile_definitions(oristudio_core PRIVATE ORISTUDIO_HAVE_MUMPS=1)
  else()
    message(STATUS "MUMPS not found (install libmumps-seq-dev): indefinite tangents use CHOLMOD's simplicial LDL'")
  endif()
else()
  message(STATUS "MUMPS disabled (ORISTUDIO_USE_MUMPS=OFF): indefinite tangents use CHOLMOD's simplicial LDL'")
endif()

install(TARGETS oristudio_core EXPORT OriStudioTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Only the public headers (include/oristudio), never src/.
install(DIRECTORY include/oristudio DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
