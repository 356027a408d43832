#include "view_directory.hpp"

#include <algorithm>
#include <fstream>

#include "tp/diagnostics.hpp"
#include "view_format.hpp"

namespace tp::viewer {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kMaxDepth = 6;  // runs/<trial>/view/layers/<file> is 5 deep

bool hasViewerExtension(std::string_view name) {
  for (std::string_view ext : {".json", ".csv", ".md", ".u8", ".u16"})
    if (name.size() > ext.size() && name.substr(name.size() - ext.size()) == ext) return true;
  return false;
}

// No characters that HTML, a URL or a shell would read as syntax, and no control characters.
bool plainName(std::string_view part) {
  for (unsigned char c : part)
    if (c < 0x20 || c == 0x7f ||
        std::string_view("\"'<>&\\%?#").find(char(c)) != std::string_view::npos)
      return false;
  return true;
}

json readJsonObject(const fs::path& file) {
  std::ifstream in(file);
  json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_object() ? j : json::object();
}

ViewKind classify(const fs::path& dir) {
  const json summary = readJsonObject(dir / "summary.json");
  if (summary.contains("planners") || fs::is_regular_file(dir / "trials.csv"))
    return ViewKind::bench;
  if (summary.contains("outcome") || fs::is_regular_file(dir / kManifestFile)) return ViewKind::run;
  throw InputError(dir.string() +
                   ": not a run directory (summary.json with `outcome`, written by `tplan run "
                   "--out`) nor a benchmark directory (summary.json with `planners` and "
                   "trials.csv, written by `tplan bench --out`)");
}

}  // namespace

const char* toString(ViewKind k) { return k == ViewKind::bench ? "bench" : "run"; }

bool isViewerFile(std::string_view relative) {
  if (relative.empty() || relative.front() == '/' || !hasViewerExtension(relative)) return false;
  int depth = 0;
  std::size_t begin = 0;
  while (begin <= relative.size()) {
    const std::size_t end = std::min(relative.find('/', begin), relative.size());
    const std::string_view part = relative.substr(begin, end - begin);
    if (part.empty() || part.front() == '.' || !plainName(part)) return false;
    if (++depth > kMaxDepth) return false;
    begin = end + 1;
  }
  return true;
}

bool isTrialFile(std::string_view relative) { return relative.rfind("runs/", 0) == 0; }

ViewListing listViewDirectory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string() +
                     ": no such directory (a `tplan run --out` or `tplan bench "
                     "--out` directory)");
  ViewListing l;
  l.kind = classify(dir);
  l.name = fs::absolute(dir).lexically_normal().filename().string();
  if (l.name.empty())
    l.name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  fs::recursive_directory_iterator it(dir, fs::directory_options::none, ec), end;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.front() == '.' || it.depth() >= kMaxDepth - 1)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_symlink() || !it->is_regular_file()) continue;
    const std::string relative = it->path().lexically_relative(dir).generic_string();
    if (isViewerFile(relative)) l.files.push_back(relative);
  }
  if (ec) throw InputError(dir.string() + ": cannot list: " + ec.message());
  std::sort(l.files.begin(), l.files.end());
  return l;
}

json listingJson(const ViewListing& l) {
  return {{"format", kViewFormat},
          {"format_version", kViewFormatVersion},
          {"kind", toString(l.kind)},
          {"name", l.name},
          {"files", l.files}};
}

}  // namespace tp::viewer
