# The closed-loop simulator (SPEC §6): the true world, the LiDAR emulator, the vehicle, the
# follower, the judge and the 100 Hz loop. Each part is a library of its own.
foreach(part IN ITEMS world lidar)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
