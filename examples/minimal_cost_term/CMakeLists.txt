# A cost-term plugin built outside the TerrainPlanner tree, against an installed TerrainPlanner:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/install && cmake --build build
#   tplan plugins --plugin-dir build/plugins
cmake_minimum_required(VERSION 3.25)
project(roughness_cost LANGUAGES CXX)

find_package(TerrainPlanner 0.1 REQUIRED)
set(TP_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")
tp_add_plugin(roughness roughness_cost.cpp)
