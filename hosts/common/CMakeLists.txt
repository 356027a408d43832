# What every host shares: staged output directories, JSON helpers, and the Cairo drawing of
# rasters and figures (layer previews, the paper's Fig. 2 and Fig. 5).
add_library(tp_host_common STATIC
  output_directory.cpp plugin_listing.cpp layer_stats.cpp
  synthetic_soil.cpp cairo_handles.cpp colormap.cpp raster_png.cpp plot_parts.cpp
  layer_info.cpp layer_preview.cpp fusion_figure.cpp log_heatmap_figure.cpp plan_figure.cpp
  sample_stats.cpp tick_profile_json.cpp exact_number.cpp)
target_include_directories(tp_host_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_host_common PUBLIC tp_core nlohmann_json::nlohmann_json PkgConfig::CAIRO)
tp_precompile_headers(tp_host_common)
