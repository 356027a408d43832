# The closed-loop simulator (SPEC §6): the true world, the LiDAR emulator, the vehicle, the
# follower, the judge and the 100 Hz loop. Each part is a library of its own.
# TEMPORARY while the parts are written in parallel: TP_DEV_SKIP lists parts not to configure.
foreach(part IN ITEMS world lidar)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt AND NOT part IN_LIST TP_DEV_SKIP)
    add_subdirectory(${part})
  endif()
endforeach()

# The loop's own parts: the vehicle, the follower and the judge.
add_library(tp_sim STATIC
  vehicle_kinematics.cpp path_follower.cpp terrain_contact.cpp rigid_wheel_sinkage.cpp judge.cpp)
target_include_directories(tp_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_sim PUBLIC tp_core)
if(TARGET tp_sim_world AND TARGET tp_sim_lidar AND TARGET tp_perception)
  target_sources(tp_sim PRIVATE simulation_params.cpp sim_settings.cpp simulation.cpp
                               run_summary.cpp run_figures.cpp)
  target_link_libraries(tp_sim PUBLIC tp_sim_world tp_sim_lidar tp_perception tp_host_common)
endif()
