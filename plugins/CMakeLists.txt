# One plugin per folder; each folder with a CMakeLists.txt is built (tp_add_plugin) into the
# build's plugin directory. Adding a plugin needs no edit here.
file(GLOB TP_PLUGIN_LISTS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT TP_PLUGIN_LISTS)
foreach(list_file IN LISTS TP_PLUGIN_LISTS)
  get_filename_component(plugin_dir "${list_file}" DIRECTORY)
  add_subdirectory("${plugin_dir}")
endforeach()
