# An OriStudio objective plugin built out of tree, against an installed OriStudio or a build tree:
#   cmake -S . -B build -DOriStudio_DIR=<prefix>/lib/cmake/OriStudio   (installed)
#   cmake -S . -B build -DOriStudio_DIR=<oristudio build folder>        (build tree)
cmake_minimum_required(VERSION 3.20)
project(ExampleObjectivePlugin LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(OriStudio REQUIRED)

# One call: builds ori-node-target.so with the API-version entry points the loader checks.
oristudio_add_plugin(node-target SOURCES node_target.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
