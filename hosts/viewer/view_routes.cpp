#include "view_routes.hpp"

#include <system_error>

#include "tp/diagnostics.hpp"
#include "view_directory.hpp"

namespace tp::viewer {

namespace fs = std::filesystem;

namespace {

Reply text(int status, std::string message) {
  return {status, "text/plain; charset=utf-8", std::move(message) + "\n", {}};
}

bool allowedHost(std::string_view host, unsigned short port) {
  if (host.empty()) return true;  // HTTP/1.0 clients send none
  const std::string suffix = ":" + std::to_string(port);
  for (std::string_view name : {"127.0.0.1", "localhost"})
    if (host == name || host == std::string(name) + suffix) return true;
  return false;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

Reply dataFile(const Site& site, std::string_view encoded) {
  std::string relative;
  if (!percentDecode(encoded, relative) || !isViewerFile(relative))
    return text(404, "not a viewer file");
  const fs::path file = site.root / relative;
  std::error_code ec;
  // A symbolic link could lead out of the directory: only plain files are served.
  if (fs::is_symlink(fs::symlink_status(file, ec)) || !fs::is_regular_file(file, ec))
    return text(404, "no such file: " + relative);
  return {200, contentType(relative), {}, file};
}

}  // namespace

bool percentDecode(std::string_view in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out.push_back(in[i]);
      continue;
    }
    if (i + 2 >= in.size()) return false;
    const int hi = hexDigit(in[i + 1]), lo = hexDigit(in[i + 2]);
    if (hi < 0 || lo < 0) return false;
    out.push_back(char(hi * 16 + lo));
    i += 2;
  }
  return true;
}

std::string contentType(std::string_view path) {
  auto ends = [&](std::string_view ext) {
    return path.size() >= ext.size() && path.substr(path.size() - ext.size()) == ext;
  };
  if (ends(".json")) return "application/json";
  if (ends(".csv")) return "text/csv; charset=utf-8";
  if (ends(".md")) return "text/markdown; charset=utf-8";
  if (ends(".html")) return "text/html; charset=utf-8";
  return "application/octet-stream";
}

Reply route(const Site& site, std::string_view method, std::string_view target,
            std::string_view host) {
  if (!allowedHost(host, site.port)) return text(403, "tplan view answers 127.0.0.1 only");
  if (method != "GET" && method != "HEAD") return text(405, "GET or HEAD only");
  const std::string_view path = target.substr(0, target.find_first_of("?#"));
  if (path == "/" || path == "/index.html") return {200, "text/html; charset=utf-8", site.page, {}};
  if (path == "/api/listing") {
    try {
      return {200, "application/json", listingJson(listViewDirectory(site.root)).dump(), {}};
    } catch (const InputError& e) {
      return text(500, e.what());
    }
  }
  constexpr std::string_view kData = "/data/";
  if (path.substr(0, kData.size()) == kData) return dataFile(site, path.substr(kData.size()));
  return text(404, "no such page");
}

}  // namespace tp::viewer
