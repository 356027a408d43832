# Mapping from sensor data as the vehicle does it (SPEC §6), shared by the simulator and the
# RGator host: clouds -> voxel filter -> elevation mosaic + OctoMap occupancy -> map changes.
add_library(tp_perception_scan INTERFACE)
target_include_directories(tp_perception_scan INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_perception_scan INTERFACE pcl_common Eigen3::Eigen)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
