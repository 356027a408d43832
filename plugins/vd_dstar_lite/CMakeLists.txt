add_library(tp_vd_dstar_lite_engine STATIC lattice_sweep_index.cpp lattice_state_index.cpp
                                           lattice_search_graph.cpp
                                           lattice_dstar_lite.cpp backbone_goals.cpp)
target_include_directories(tp_vd_dstar_lite_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_vd_dstar_lite_engine PUBLIC tp_core)
tp_add_plugin(vd_dstar_lite vd_dstar_lite.cpp)
target_link_libraries(tp_plugin_vd_dstar_lite PRIVATE tp_vd_dstar_lite_engine)
tp_plugin_test_library(tp_vd_dstar_lite_engine)
