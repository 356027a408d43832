# The OMPL planner plugin: the reusable OMPL glue is core/ompl_bridge (tp_ompl_bridge); this
# library is the plugin's own part (obstacle-only validity, path re-check, tree, termination),
# linked into the plugin and into the plugin tests.
add_library(tp_ompl_planner_parts STATIC obstacle_evaluator.cpp path_check.cpp planner_tree.cpp
                                         termination.cpp)
target_include_directories(tp_ompl_planner_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_ompl_planner_parts PUBLIC tp_core tp_ompl_bridge)
tp_add_plugin(ompl_planner ompl_planner.cpp)
target_link_libraries(tp_plugin_ompl_planner PRIVATE tp_ompl_planner_parts)
tp_plugin_test_library(tp_ompl_planner_parts)
