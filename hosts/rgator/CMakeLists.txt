# The RGator host (issue 9): the vehicle's pipeline on logged sensor data. `tplan replay` runs
# it; the ROS 1 node is a later part.
add_library(tp_rgator STATIC
  replay_params.cpp cloud_file.cpp las_file.cpp pose_interpolation.cpp replay_log.cpp replay_manifest.cpp
  replay_run.cpp replay.cpp replay_output.cpp ros_params.cpp)
target_include_directories(tp_rgator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_rgator PUBLIC tp_core tp_onboard tp_perception tp_host_common
                      yaml-cpp pcl_common pcl_io nlohmann_json::nlohmann_json)
tp_precompile_headers(tp_rgator)
