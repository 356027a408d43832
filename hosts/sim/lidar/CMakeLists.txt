# The LiDAR emulator (SPEC §6): rays cast against the true surface (ground + obstacles) through a
# max-mipmap, with range/height noise and dropouts, delivered as a perception::LidarScan.
add_library(tp_sim_lidar STATIC
  height_mipmap.cpp column_ray_cast.cpp gaussian_draws.cpp lidar_params.cpp sensor_pose.cpp
  lidar_emulator.cpp)
target_include_directories(tp_sim_lidar PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_sim_lidar PUBLIC tp_core tp_perception_scan pcl_common)
tp_precompile_headers(tp_sim_lidar)
