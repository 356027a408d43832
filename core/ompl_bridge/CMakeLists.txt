# tp_ompl_bridge: OMPL on TerrainPlanner's primitive sets and edge evaluator — the state space,
# validity and motion checking, the terrain-cost objective, a k-d tree nearest-neighbour
# structure, planners by name. A separate library so that tp_core does not depend on OMPL; link
# it wherever OMPL planners run.
file(GLOB TP_OMPL_BRIDGE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(tp_ompl_bridge STATIC ${TP_OMPL_BRIDGE_SOURCES})
target_include_directories(tp_ompl_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tp_ompl_bridge PUBLIC tp_core tp_ompl)
tp_precompile_headers(tp_ompl_bridge)
