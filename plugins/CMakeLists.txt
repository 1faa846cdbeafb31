# Built-in plugins: every one is an ordinary plugin library, loaded at run time like any other.
set(_plugins
  linear-bar laws/linear_bar.cpp
  linear-spring laws/linear_spring.cpp
  ogden-bar laws/ogden_bar.cpp
  enhanced-linear-spring laws/enhanced_linear_spring.cpp
  calibrated-spring laws/calibrated_spring.cpp
  superlinear-bend laws/superlinear_bend.cpp
  stored-energy objectives/stored_energy.cpp
  energy-barrier objectives/energy_barrier.cpp
  reaction-at-end objectives/reaction_at_end.cpp)
list(LENGTH _plugins _n)
math(EXPR _last "${_n} - 1")
foreach(i RANGE 0 ${_last} 2)
  math(EXPR j "${i} + 1")
  list(GET _plugins ${i} name)
  list(GET _plugins ${j} src)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${src}")
    oristudio_add_plugin(${name} SOURCES ${src})
  endif()
endforeach()
