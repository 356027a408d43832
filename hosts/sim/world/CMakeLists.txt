# The simulator's true world (SPEC §6): the generated or real terrain with its obstacles, the true
# soil parameters per soil patch, and the prior map the planner starts from. It reads the soil
# table itself and links no plugin: the judge must not share the planner's code.
add_library(tp_sim_world STATIC
  grid_components.cpp soil_table_file.cpp world_params.cpp sim_world.cpp prior_map.cpp)
target_include_directories(tp_sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_sim_world PUBLIC tp_core PRIVATE yaml-cpp)
tp_precompile_headers(tp_sim_world)
