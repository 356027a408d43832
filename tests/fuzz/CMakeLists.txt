# libFuzzer targets (TP_FUZZ=ON, clang): one per input reader; README.md says how to run them.
# The whole tree is built with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt); only these executables link libFuzzer's main.
add_custom_target(tp_fuzzers)

function(tp_add_fuzzer name)
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_include_directories(${name}_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name}_fuzzer PRIVATE tp_core ${ARGN})
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name}_fuzzer PRIVATE TP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             TP_FUZZ_PLUGIN_DIR="${TP_PLUGIN_OUTPUT_DIR}")
  add_dependencies(tp_fuzzers ${name}_fuzzer)
endfunction()

tp_add_fuzzer(config tp_sim)
tp_add_fuzzer(vehicle)
tp_add_fuzzer(soil_table tp_soil_bekker_model tp_sim_world)
tp_add_fuzzer(dem GDAL::GDAL)
tp_add_fuzzer(map_server GDAL::GDAL)
tp_add_fuzzer(native_map)
tp_add_fuzzer(lattice)
tp_add_fuzzer(sensor_log tp_perception)
tp_add_fuzzer(pcd tp_perception)
tp_add_fuzzer(las tp_rgator)
if(TP_ROS_FOUND)  # the rosbag reader, when hosts/ros is built; its headers are C++17
  tp_add_fuzzer(rosbag tp_ros1)
  set_source_files_properties(rosbag_fuzzer.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
endif()

# The config fuzzer validates plugin sections against the plugins' own schemas, so it needs
# the plugins a shipped config names (OMPL's adapter is left out: its schema is OMPL's).
get_property(plugin_targets GLOBAL PROPERTY TP_PLUGIN_TARGETS)
foreach(t IN LISTS plugin_targets)
  if(NOT t MATCHES "ompl|fixture")
    add_dependencies(config_fuzzer ${t})
  endif()
endforeach()
