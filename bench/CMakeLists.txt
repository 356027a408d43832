find_package(benchmark REQUIRED)
file(GLOB TP_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(tp_bench ${TP_BENCH_SOURCES})
target_link_libraries(tp_bench PRIVATE tp_core tp_ompl benchmark::benchmark_main)
