# The mapping library (SPEC §6): LiDAR scans -> voxel filter -> elevation mosaic + OctoMap
# occupancy (+ soil votes) -> the belief map's layers and the changed regions.
add_library(tp_perception STATIC
  mapping_params.cpp mapping_stats.cpp cell_set.cpp scan_key_set.cpp elevation_mosaic.cpp occupancy_octree.cpp
  soil_votes.cpp residual_grid.cpp ground_model.cpp cell_hits.cpp terrain_mapper.cpp
  sensor_log.cpp csv_rows.cpp pcd_header.cpp)
target_include_directories(tp_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tp_perception SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(tp_perception PUBLIC tp_core tp_perception_scan pcl_common pcl_filters
                      pcl_io nlohmann_json::nlohmann_json ${OCTOMAP_LIBRARIES})
tp_precompile_headers(tp_perception)
