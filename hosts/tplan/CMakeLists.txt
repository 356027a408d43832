# Each subcommand lives in its own *_command.cpp and is registered in main.cpp.
file(GLOB TP_TPLAN_COMMANDS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp")
add_executable(tplan main.cpp ${TP_TPLAN_COMMANDS})
target_link_libraries(tplan PRIVATE tp_core tp_host_common CLI11::CLI11)
install(TARGETS tplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
