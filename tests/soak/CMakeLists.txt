# The soak test of issue 11 (README.md): tp_soak drives the hybrid pipeline through a long
# simulated patrol with map changes and checks that resident memory stays bounded; under ASan
# LeakSanitizer checks for leaks at exit.
add_executable(tp_soak soak_main.cpp soak_run.cpp map_events.cpp changing_world.cpp
               resident_memory.cpp)
target_link_libraries(tp_soak PRIVATE tp_core tp_sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(tp_soak PRIVATE
  TP_SOAK_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/soak.yaml")
# The plugins soak.yaml names: they load from the build's plugin directory.
add_dependencies(tp_soak tp_plugin_dubins tp_plugin_slope tp_plugin_soil_bekker
                 tp_plugin_attitude tp_plugin_vd_rrt_star tp_plugin_vd_dstar_lite)

# 20 000 ticks (200 s simulated, ~16 legs, ~100 map changes): short enough for the ASan pass.
# The exit code carries every check (bound, outcome, goals and repairs).
add_test(NAME Soak.ShortRun
  COMMAND tp_soak --ticks 20000 --min-goals 5 --min-repairs 5 --json)
set_tests_properties(Soak.ShortRun PROPERTIES LABELS soak TIMEOUT 600)
tp_precompile_headers(tp_soak)
