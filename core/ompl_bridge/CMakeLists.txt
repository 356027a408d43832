# tp_ompl_bridge: OMPL state spaces on TerrainPlanner's primitive sets. A separate library so
# that tp_core does not depend on OMPL; link it wherever OMPL planners run.
add_library(tp_ompl_bridge STATIC src/primitive_state_space.cpp)
target_include_directories(tp_ompl_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tp_ompl_bridge PUBLIC tp_core tp_ompl)
