find_package(GTest REQUIRED)
include(GoogleTest)

set(TP_TEST_DEFINITIONS
  TP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TP_PLUGIN_DIR="${TP_PLUGIN_OUTPUT_DIR}"
  TP_FIXTURE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/test-fixtures"
  TP_TPLAN="$<TARGET_FILE:tplan>")

add_subdirectory(fixtures)

# One test binary per tree that tests/ mirrors: core/, plugins/, hosts/.
# `dir` ending in "/" takes only the files directly in it (its sub-folders have binaries of
# their own); otherwise the whole tree below it.
function(tp_add_test_binary name dir)
  if(dir MATCHES "/$")
    file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}*.cpp")
  else()
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
  endif()
  add_executable(${name} ${sources} support/test_support.cpp support/test_pipeline.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE tp_core GTest::gtest_main GTest::gmock yaml-cpp GDAL::GDAL
                        nlohmann_json::nlohmann_json ${ARGN})
  target_compile_definitions(${name} PRIVATE ${TP_TEST_DEFINITIONS})
  add_dependencies(${name} tp_test_fixtures tplan)
  tp_precompile_headers(${name} TESTS)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

tp_add_test_binary(tp_core_tests core tp_ompl tp_ompl_bridge)
get_property(TP_PLUGIN_TEST_LIBRARIES GLOBAL PROPERTY TP_PLUGIN_TEST_LIBRARIES)
# tp_sim: the shipped configs carry the simulator's sections (sim_settings.hpp).
tp_add_test_binary(tp_plugin_tests plugins ${TP_PLUGIN_TEST_LIBRARIES} tp_ompl tp_sim)
tp_add_test_binary(tp_host_tests hosts/ tp_host_common)
tp_add_test_binary(tp_bench_host_tests hosts/bench tp_benchmark tp_sim)
tp_add_test_binary(tp_viewer_tests hosts/viewer tp_viewer tp_sim)
# Fault injection (tests/fault): plugins that fail on purpose, limits, atomic results.
add_subdirectory(fault/plugins)
tp_add_test_binary(tp_fault_tests fault/ tp_sim tp_benchmark)
# The bench's hand-made rows, for the atomic-results test.
target_sources(tp_fault_tests PRIVATE hosts/bench/synthetic_rows.cpp)
target_include_directories(tp_fault_tests PRIVATE hosts/bench)
target_compile_definitions(tp_fault_tests PRIVATE
  TP_FAULT_PLUGIN_DIR="${PROJECT_BINARY_DIR}/test-fault-plugins")
# The plugins the fault tests' configs name (configs/default.yaml, hybrid.yaml).
add_dependencies(tp_fault_tests tp_fault_plugins tp_plugin_dubins tp_plugin_slope
                 tp_plugin_soil_bekker tp_plugin_attitude tp_plugin_vd_rrt_star
                 tp_plugin_vd_dstar_lite)
# The simulator's and the perception's parts, one binary each (hosts/sim/*, hosts/perception).
foreach(part IN ITEMS sim/world sim/lidar perception sim)
  string(REPLACE "/" "_" lib "tp_${part}")
  if(TARGET ${lib})
    set(dir "hosts/${part}")
    if(part STREQUAL "sim")
      set(dir "hosts/sim/")
    endif()
    tp_add_test_binary(${lib}_tests ${dir} ${lib})
  endif()
endforeach()

# The RGator host's replay (hosts/rgator); tp_sim records the logs its key test replays.
tp_add_test_binary(tp_rgator_tests hosts/rgator tp_rgator tp_sim)
# The ROS 1 side (hosts/ros), when built. Its tests include ROS headers, which C++20 cannot
# compile (hosts/ros/CMakeLists.txt): C++17, like the library; the simulator fixture is C++20.
if(TP_ROS_FOUND)
  tp_add_test_binary(tp_ros_tests hosts/ros tp_ros1 tp_sim)
  target_sources(tp_ros_tests PRIVATE hosts/rgator/replay_fixtures.cpp)
  target_include_directories(tp_ros_tests PRIVATE hosts/rgator)
  file(GLOB TP_ROS_TEST_SOURCES CONFIGURE_DEPENDS hosts/ros/*.cpp)
  list(REMOVE_ITEM TP_ROS_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hosts/ros/sim_log_fixture.cpp)
  # The precompiled headers are C++20's: these sources parse their own.
  set_source_files_properties(${TP_ROS_TEST_SOURCES} PROPERTIES COMPILE_OPTIONS -std=c++17
                              SKIP_PRECOMPILE_HEADERS ON)
endif()
add_subdirectory(soak)  # issue 11's soak: tp_soak, Soak.ShortRun (tests/soak/README.md)

# Installs the project into a temporary prefix and builds examples/ against it.
add_test(NAME out_of_tree_plugin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree/out_of_tree_test.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${TP_SANITIZE} ${CMAKE_CXX_COMPILER})
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 900)
