# The web replay viewer (docs/viewer.md): the view data `tplan run --out` writes, the local
# HTTP server of `tplan view` (Boost.Beast, header-only) and the self-contained page of
# `tplan export-html`. The front end (web/, Vite) is built into web/dist/index.html, which is
# committed, so that building needs no npm; the page is compiled into the library.
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

set(TP_VIEWER_PAGE "${CMAKE_CURRENT_SOURCE_DIR}/web/dist/index.html")
set(TP_VIEWER_PAGE_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_page.cpp")
add_custom_command(OUTPUT ${TP_VIEWER_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${TP_VIEWER_PAGE} -DOUT=${TP_VIEWER_PAGE_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedPage.cmake
  DEPENDS ${TP_VIEWER_PAGE} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedPage.cmake
  COMMENT "Embedding the viewer page" VERBATIM)

add_library(tp_viewer STATIC
  layer_encoding.cpp derived_layers.cpp run_view_json.cpp run_view_data.cpp view_directory.cpp
  byte_encoding.cpp html_export.cpp view_routes.cpp view_server.cpp ${TP_VIEWER_PAGE_CPP})
target_include_directories(tp_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp_viewer PUBLIC tp_sim tp_host_common nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers Threads::Threads ZLIB::ZLIB)

# The browser test (scripts/viewer-e2e.sh): headless Debian Chromium driven by playwright-core
# opens the viewer on a recorded run and a smoke benchmark; screenshots go to
# <build>/test-artifacts/viewer. Exit 77 (skipped, with the reason) when node or chromium is
# missing. Not in the sanitizer build: it drives `tplan run` end to end. Registered from the
# top directory, after its enable_testing().
function(tp_add_viewer_e2e_test)
  add_test(NAME viewer_e2e
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/viewer-e2e.sh $<TARGET_FILE:tplan>
            ${PROJECT_BINARY_DIR}/test-artifacts/viewer)
  set_tests_properties(viewer_e2e PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
endfunction()
if(TP_BUILD_TESTS AND NOT TP_SANITIZE)
  cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL tp_add_viewer_e2e_test)
endif()
tp_precompile_headers(tp_viewer)
