find_package(benchmark REQUIRED)
file(GLOB TP_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(tp_bench ${TP_BENCH_SOURCES})
target_link_libraries(tp_bench PRIVATE tp_core tp_ompl benchmark::benchmark_main)
target_compile_definitions(tp_bench PRIVATE TP_PLUGIN_DIR="${TP_PLUGIN_OUTPUT_DIR}"
                                            TP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tp_bench tp_plugin_slope tp_plugin_soil_bekker tp_plugin_attitude)
