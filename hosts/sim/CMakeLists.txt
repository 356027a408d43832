# The closed-loop simulator (SPEC §6): the true world, the LiDAR emulator, the vehicle, the
# follower, the judge and the 100 Hz loop. Each part is a library of its own.
add_subdirectory(world)
add_subdirectory(lidar)

# The loop's own parts: the vehicle, the follower, the judge and the loop itself.
add_library(tp_sim STATIC
  vehicle_kinematics.cpp path_follower.cpp terrain_contact.cpp rigid_wheel_sinkage.cpp judge.cpp
  simulation_params.cpp sim_settings.cpp simulation.cpp run_summary.cpp run_figures.cpp)
target_include_directories(tp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_sim PUBLIC tp_core tp_sim_world tp_sim_lidar tp_perception tp_onboard
                      tp_host_common)
tp_precompile_headers(tp_sim)
