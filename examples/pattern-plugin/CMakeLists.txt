# Two OriStudio pattern plugins built out of tree, against an installed OriStudio or a build tree:
#   cmake -S . -B build -DOriStudio_DIR=<prefix>/lib/cmake/OriStudio   (installed)
#   cmake -S . -B build -DOriStudio_DIR=<oristudio build folder>        (build tree)
cmake_minimum_required(VERSION 3.20)
project(ExamplePatternPlugins LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(OriStudio REQUIRED)

# One call per plugin: builds ori-<name>.so with the API-version entry points the loader checks.
oristudio_add_plugin(zigzag SOURCES zigzag.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
oristudio_add_plugin(kresling-storey SOURCES kresling_storey.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)

# A check of a plugin's exact node Jacobian against central differences of generate().
add_executable(check_jacobian check_jacobian.cpp)
target_link_libraries(check_jacobian PRIVATE OriStudio::core)
