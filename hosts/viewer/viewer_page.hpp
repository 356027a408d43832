#pragma once

#include <string_view>

namespace tp::viewer {

// The built front end, web/dist/index.html (one file: Vite inlines its scripts and styles),
// compiled into the program so that `tplan view` needs no files beside it.
std::string_view viewerPage();

}  // namespace tp::viewer
