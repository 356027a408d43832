# tp_add_plugin(NAME SOURCES...) builds a plugin as a MODULE library named tp_<NAME>.so.
# In this tree it lands in the build's plugin directory; out of tree (find_package) it is
# written to the caller's binary dir unless TP_PLUGIN_OUTPUT_DIR is set.
function(tp_add_plugin name)
  set(target tp_plugin_${name})
  add_library(${target} MODULE ${ARGN})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME "tp_${name}"
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED TP_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${TP_PLUGIN_OUTPUT_DIR}")
  endif()
  if(TARGET tp_core)
    target_link_libraries(${target} PRIVATE tp_core)
    set_property(GLOBAL APPEND PROPERTY TP_PLUGIN_TARGETS ${target})
  else()
    target_link_libraries(${target} PRIVATE TerrainPlanner::core)
  endif()
  if(DEFINED TP_PLUGIN_SUBDIR)
    # lib/terrainplanner/plugins/ -> lib/
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION "${TP_PLUGIN_SUBDIR}")
  endif()
endfunction()
