# The Bekker model is a static library too, so tests can check the formulas directly.
add_library(tp_soil_bekker_model STATIC bekker_sinkage.cpp soil_table.cpp)
target_include_directories(tp_soil_bekker_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_soil_bekker_model PUBLIC tp_core PRIVATE yaml-cpp)
tp_add_plugin(soil_bekker soil_bekker_cost.cpp)
target_link_libraries(tp_plugin_soil_bekker PRIVATE tp_soil_bekker_model)
tp_plugin_test_library(tp_soil_bekker_model)
