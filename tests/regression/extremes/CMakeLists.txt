# Extremes: stability at the limits of geometry, stiffness, scale, displacement and design
# (docs/extremes.md). Every case asserts a right answer within a tolerance or a clear error.
file(GLOB _extremes_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
oristudio_test_executable(extremes_tests KIND regression SANITIZE SOURCES ${_extremes_tests} LIBS oristudio_studio)
add_dependencies(extremes_tests oristudio)
