#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace tp::viewer {

// What the viewer's server answers to one request, before it is put on the wire.
struct Reply {
  int status = 200;
  std::string content_type;
  std::string body;            // the answer, unless `file` is set
  std::filesystem::path file;  // a data file to send as it is
};

// What the server serves: the page and one directory's viewer files.
struct Site {
  std::filesystem::path root;
  std::string page;
  unsigned short port = 0;
};

// The routes of `tplan view` (docs/viewer.md):
//   GET /              the page (hosts/viewer/web/dist/index.html)
//   GET /api/listing   listingJson of the directory, listed afresh
//   GET /data/<path>   a file of the listing's kind (isViewerFile), from below the root only
// HEAD as GET. Other methods: 405. A Host header other than 127.0.0.1 or localhost (with the
// server's port) gets 403, so that no other site's page can reach the server through DNS
// rebinding.
Reply route(const Site& site, std::string_view method, std::string_view target,
            std::string_view host);

// The media type the viewer's files are sent with, by extension.
std::string contentType(std::string_view path);

// Decodes %XX escapes of a URL path into `out`; false on a malformed escape.
bool percentDecode(std::string_view in, std::string& out);

}  // namespace tp::viewer
