# One plugin per folder; each folder with a CMakeLists.txt is built (tp_add_plugin) into the
# build's plugin directory. Adding a plugin needs no edit here.
# A plugin whose tests use a library of its own (the model behind the plugin) declares it with
# tp_plugin_test_library(); tests/ links every library so declared into tp_plugin_tests.
function(tp_plugin_test_library lib)
  set_property(GLOBAL APPEND PROPERTY TP_PLUGIN_TEST_LIBRARIES ${lib})
endfunction()

file(GLOB TP_PLUGIN_LISTS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT TP_PLUGIN_LISTS)
foreach(list_file IN LISTS TP_PLUGIN_LISTS)
  get_filename_component(plugin_dir "${list_file}" DIRECTORY)
  add_subdirectory("${plugin_dir}")
endforeach()
