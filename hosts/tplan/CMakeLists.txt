# Each subcommand lives in its own *_command.cpp and is registered in main.cpp.
file(GLOB TP_TPLAN_COMMANDS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp")
# soil_surface.cpp draws the paper's Fig. 2 for `tplan costmap` from the Bekker model.
add_executable(tplan main.cpp ${TP_TPLAN_COMMANDS} soil_surface.cpp pose_option.cpp)
target_link_libraries(tplan PRIVATE tp_core tp_host_common tp_soil_bekker_model CLI11::CLI11)
install(TARGETS tplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
