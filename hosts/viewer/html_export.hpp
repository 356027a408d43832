#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace tp::viewer {

struct ExportOptions {
  // A bench's trials keep their trajectory at this many samples per second of sim time (the
  // first and the last always), so that thousands of trials fit into one page; 0: all.
  double trial_trajectory_hz = 2.0;
  // Whether a bench's trials take their view/ layers along (tens of MB each).
  bool trial_layers = false;
};

// The viewer page with every file of `dir` the viewer reads inlined (gzip + base64 in
// <script type="application/octet-stream" data-tp-file=...> elements, the listing as JSON in
// <script id="tp-listing">), so that the one file opens offline (docs/viewer.md).
std::string exportHtml(const std::filesystem::path& dir, std::string_view page,
                       const ExportOptions& options = {});

// Keeps the header, the first and the last row, and a row whenever `hz` allows another one.
// Rows are copied as they are; the first column must be the time (trajectory.csv's t_s).
std::string decimateTrajectoryCsv(std::string_view csv, double hz);

}  // namespace tp::viewer
