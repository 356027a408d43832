# tp_core: the interfaces, the terrain map, map I/O, the plugin registry and the YAML wiring.
# It knows no concrete plugin.
file(GLOB_RECURSE TP_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(tp_core SHARED ${TP_CORE_SOURCES})
add_library(TerrainPlanner::core ALIAS tp_core)
set_target_properties(tp_core PROPERTIES OUTPUT_NAME terrainplanner_core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  EXPORT_NAME core)
target_include_directories(tp_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tp_core
  PUBLIC Eigen3::Eigen Boost::headers Boost::filesystem ${CMAKE_DL_LIBS}
  PRIVATE yaml-cpp GDAL::GDAL noise fcl octomap)
target_compile_features(tp_core PUBLIC cxx_std_20)

install(TARGETS tp_core EXPORT TerrainPlannerTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Lattice primitive files are JSON (tp/motion/lattice_file.hpp).
target_link_libraries(tp_core PRIVATE nlohmann_json::nlohmann_json)
add_subdirectory(ompl_bridge)
tp_precompile_headers(tp_core)
