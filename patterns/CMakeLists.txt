# Built-in pattern generators (plugins like any other).
# What the importers share: safe file reading, the face-based sheet builder, and for svg-file the
# SVG reader (SVG++ with its rapidxml_ns, header-only, needs Boost headers) and the crease graph
# (CGAL's 2D arrangement, exact predicates and constructions; GMP/MPFR). A static library linked
# into the importer plugins and into plugin_tests (tests/CMakeLists.txt), so the slow SVG++ and
# CGAL sources are compiled once.
find_package(Boost REQUIRED)
find_package(CGAL REQUIRED)
set(ORISTUDIO_IMPORT_SOURCES import_file.cpp face_sheet.cpp svg_reader.cpp crease_graph.cpp)
add_library(oristudio_import STATIC ${ORISTUDIO_IMPORT_SOURCES})
set_target_properties(oristudio_import PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
target_include_directories(oristudio_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(oristudio_import PUBLIC oristudio_core PRIVATE CGAL::CGAL Boost::headers)
# UBSan's vptr check fails on every downcast CGAL's arrangement iterators make from their DCEL
# base records (scripts/sanitizers/ubsan.supp says why it is CGAL's design, not a bug). A failed
# check is never cached, so each such cast paid the slow path (a pipe(2) probe of the vtable per
# check, over half of fuzz_svg's time): the one file that instantiates the arrangement is built
# without the vptr check; every other check of ORISTUDIO_SANITIZE stays on there.
if(ORISTUDIO_SANITIZE MATCHES "undefined|vptr")
  set_source_files_properties(crease_graph.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()
find_package(tinyobjloader REQUIRED)

set(_patterns
  one-crease one_crease.cpp
  one-crease-3d one_crease_3d.cpp
  three-crease three_crease.cpp
  three-crease-3d three_crease_3d.cpp
  miura miura.cpp
  miura-unit miura_unit.cpp
  fold-file fold_file.cpp
  kresling kresling.cpp
  yoshimura yoshimura.cpp
  waterbomb waterbomb.cpp
  square-twist square_twist.cpp
  svg-file svg_file.cpp
  obj-file obj_file.cpp
  eggbox eggbox.cpp)
oristudio_add_builtin_plugins(${_patterns})
if(TARGET ori-fold-file)
  target_link_libraries(ori-fold-file PRIVATE nlohmann_json::nlohmann_json oristudio_import)
endif()

if(TARGET ori-svg-file)
  target_link_libraries(ori-svg-file PRIVATE oristudio_import)
endif()
# obj-file: Debian's tinyobjloader, the double-precision build.
if(TARGET ori-obj-file)
  target_link_libraries(ori-obj-file PRIVATE oristudio_import tinyobjloader::tinyobjloader_double)
endif()
