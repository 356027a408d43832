# What every host shares: staged output directories, JSON helpers.
add_library(tp_host_common STATIC output_directory.cpp plugin_listing.cpp)
target_include_directories(tp_host_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_host_common PUBLIC tp_core nlohmann_json::nlohmann_json)
