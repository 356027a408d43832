add_executable(tplan main.cpp plugins_command.cpp validate_command.cpp run_command.cpp)
target_link_libraries(tplan PRIVATE tp_core tp_host_common CLI11::CLI11)
install(TARGETS tplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
