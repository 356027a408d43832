find_package(benchmark REQUIRED)
file(GLOB TP_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(tp_bench ${TP_BENCH_SOURCES})
target_link_libraries(tp_bench PRIVATE tp_core tp_ompl benchmark::benchmark_main)
target_compile_definitions(tp_bench PRIVATE TP_PLUGIN_DIR="${TP_PLUGIN_OUTPUT_DIR}"
                                            TP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
get_property(TP_PLUGIN_TARGETS GLOBAL PROPERTY TP_PLUGIN_TARGETS)
add_dependencies(tp_bench ${TP_PLUGIN_TARGETS})
get_property(TP_PLUGIN_TEST_LIBRARIES GLOBAL PROPERTY TP_PLUGIN_TEST_LIBRARIES)
target_link_libraries(tp_bench PRIVATE ${TP_PLUGIN_TEST_LIBRARIES})
if(TARGET tp_sim_lidar)
  target_link_libraries(tp_bench PRIVATE tp_sim_lidar)
endif()
if(TARGET tp_sim_world)  # bench/world_bench.cpp: the true world and the prior map
  target_link_libraries(tp_bench PRIVATE tp_sim_world)
endif()
if(TARGET tp_perception)  # bench/mapping_bench.cpp: LiDAR scans into the belief map
  target_link_libraries(tp_bench PRIVATE tp_perception)
endif()
if(TARGET tp_sim)  # the benches that load configs/default.yaml need the simulator's sections
  target_link_libraries(tp_bench PRIVATE tp_sim)
endif()
tp_precompile_headers(tp_bench)
