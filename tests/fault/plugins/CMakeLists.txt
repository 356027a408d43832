# Plugins that misbehave on purpose (tests/fault): real Boost.DLL libraries, loaded through the
# registry like any plugin, all in one directory that the fault tests and configs name.
add_custom_target(tp_fault_plugins)
function(tp_add_fault_plugin name)
  tp_add_plugin(fault_${name} ${ARGN})
  set_target_properties(tp_plugin_fault_${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/test-fault-plugins")
  add_dependencies(tp_fault_plugins tp_plugin_fault_${name})
endfunction()

tp_add_fault_plugin(cost_term fault_cost_term.cpp)
tp_add_fault_plugin(planner fault_planner.cpp)
tp_add_fault_plugin(repairer fault_repairer.cpp)
