# Built-in pattern generators (plugins like any other).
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
  square-twist square_twist.cpp)
list(LENGTH _patterns _n)
math(EXPR _last "${_n} - 1")
foreach(i RANGE 0 ${_last} 2)
  math(EXPR j "${i} + 1")
  list(GET _patterns ${i} name)
  list(GET _patterns ${j} src)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${src}")
    oristudio_add_plugin(${name} SOURCES ${src})
  endif()
endforeach()
if(TARGET ori-fold-file)
  target_link_libraries(ori-fold-file PRIVATE nlohmann_json::nlohmann_json)
endif()
