# Each subcommand lives in its own *_command.cpp and is registered in main.cpp.
file(GLOB TP_TPLAN_COMMANDS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp")
# The git commit a run records (summary.json), refreshed at every build.
set(TP_BUILD_INFO "${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.hpp")
add_custom_target(tp_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${TP_BUILD_INFO}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteBuildInfo.cmake
  BYPRODUCTS ${TP_BUILD_INFO} VERBATIM)
# soil_surface.cpp draws the paper's Fig. 2 for `tplan costmap` from the Bekker model.
add_executable(tplan main.cpp ${TP_TPLAN_COMMANDS} soil_surface.cpp pose_option.cpp
               config_loading.cpp)
add_dependencies(tplan tp_build_info)
target_include_directories(tplan PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tplan PRIVATE tp_core tp_host_common tp_sim tp_soil_bekker_model CLI11::CLI11
                      tp_viewer tp_benchmark tp_rgator)
if(TP_ROS_FOUND)  # tplan ros, tplan export-bag and `tplan replay BAG.bag`
  target_sources(tplan PRIVATE ros/ros_command.cpp)
  target_include_directories(tplan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(tplan PRIVATE TP_WITH_ROS)
  target_link_libraries(tplan PRIVATE tp_ros1)
endif()
install(TARGETS tplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
tp_precompile_headers(tplan)
