cmake_minimum_required(VERSION 3.25)
# C is enabled because PCL's config pulls VTK, whose config needs MPI::MPI_C (SPEC §1).
project(TerrainPlanner VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TP_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(TP_BUILD_TESTS "Build the tests" ON)
option(TP_BUILD_BENCH "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
# GCC 12's -Wrestrict misfires on `"literal" + std::string&&` inside libstdc++ (GCC bug 105329);
# with precompiled headers the same inlined code trips -Wstringop-overflow and -Warray-bounds
# (GCC bugs 105651, 106199). The sanitizer pass checks bounds at run time.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict -Wno-stringop-overflow -Wno-array-bounds)
endif()
# libFuzzer targets (tests/fuzz): clang only. They need the whole tree instrumented for
# coverage (fuzzer-no-link) and built with ASan + UBSan; only the fuzzers link libFuzzer's
# main, so the tests of such a tree are the sanitizer tests too (scripts/test.sh builds one tree
# for both). The debug level is the build type's.
option(TP_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies TP_SANITIZE)" OFF)
if(TP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TP_FUZZ=ON needs clang (e.g. CXX=clang++-14 CC=clang-14)")
  endif()
  set(TP_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(TP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Layout shared by the build tree and an install: bin/tplan finds its plugins in
# ../lib/terrainplanner/plugins, so neither needs an absolute path compiled in.
set(TP_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/terrainplanner/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(TP_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${TP_PLUGIN_SUBDIR}")
# Installed programs and plugins find libterrainplanner_core relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(GDAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(octomap REQUIRED)
# Only the PCL components the hosts use: the full set drags in VTK and Qt (SPEC §1).
find_package(PCL 1.13 REQUIRED COMPONENTS common filters io)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# OMPL 1.5.2 has no imported target (SPEC §1); wrap it in one. SYSTEM keeps its (and Eigen's)
# warnings out of ours.
find_package(ompl 1.5 REQUIRED)
add_library(tp_ompl INTERFACE)
target_include_directories(tp_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(tp_ompl INTERFACE ${OMPL_LIBRARIES} Eigen3::Eigen)

include(cmake/TerrainPlannerPlugin.cmake)
include(cmake/PrecompiledHeaders.cmake)
include(cmake/Ros1.cmake)

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(hosts)

if(TP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Package config for out-of-tree plugins: find_package(TerrainPlanner) -> TerrainPlanner::core
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/TerrainPlannerConfig.cmake.in
  "${PROJECT_BINARY_DIR}/TerrainPlannerConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TerrainPlanner")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/TerrainPlannerConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/TerrainPlannerConfig.cmake"
              "${PROJECT_BINARY_DIR}/TerrainPlannerConfigVersion.cmake"
              cmake/TerrainPlannerPlugin.cmake
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TerrainPlanner")
install(EXPORT TerrainPlannerTargets NAMESPACE TerrainPlanner::
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TerrainPlanner")
install(DIRECTORY configs/ DESTINATION "${CMAKE_INSTALL_DATADIR}/terrainplanner/configs")
