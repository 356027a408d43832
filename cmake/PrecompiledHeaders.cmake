# Precompiled headers: nlohmann/json, yaml-cpp, Eigen, PCL, OMPL and GoogleTest take 1.5-3 s
# each to parse and most translation units include several, so a target with many sources
# parses them once (cmake/precompiled/*.hpp). Off: -DTP_PRECOMPILED_HEADERS=OFF (e.g. to check
# that every file includes what it uses).
option(TP_PRECOMPILED_HEADERS "Precompile the common third-party headers per target" ON)

# tp_precompile_headers(target [TESTS])
function(tp_precompile_headers target)
  if(NOT TP_PRECOMPILED_HEADERS)
    return()
  endif()
  cmake_parse_arguments(arg "TESTS" "" "" ${ARGN})
  set(header "${PROJECT_SOURCE_DIR}/cmake/precompiled/common.hpp")
  if(arg_TESTS)
    set(header "${PROJECT_SOURCE_DIR}/cmake/precompiled/tests.hpp")
  endif()
  target_precompile_headers(${target} PRIVATE "$<BUILD_INTERFACE:${header}>")
endfunction()
