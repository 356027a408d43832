#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace tp::viewer {

// What `tplan view` and `tplan export-html` are pointed at.
enum class ViewKind {
  run,    // `tplan run --out`: summary.json, trajectory.csv, maybe view/
  bench,  // `tplan bench --out`: summary.json with `planners`, trials.csv, runs/<trial>/
};
const char* toString(ViewKind k);

// The files of a directory the viewer reads, as '/'-separated paths relative to it, sorted.
struct ViewListing {
  ViewKind kind = ViewKind::run;
  std::string name;  // the directory's own name, for the page title
  std::vector<std::string> files;
};

// Throws InputError when `dir` is neither a run nor a bench directory (saying what each has).
ViewListing listViewDirectory(const std::filesystem::path& dir);

// {"format", "format_version", "kind", "name", "files"}: what the page reads first.
nlohmann::json listingJson(const ViewListing& listing);

// Whether a relative path names a file the viewer may read: its data files (.json, .csv, .md,
// .u8, .u16) below the directory, no hidden or parent components. Everything else the server
// refuses, whatever is on the disk.
bool isViewerFile(std::string_view relative);

// Bench trials' own directories (runs/<trial>/...): export-html may leave them out.
bool isTrialFile(std::string_view relative);

}  // namespace tp::viewer
