#include "html_export.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "byte_encoding.hpp"
#include "tp/diagnostics.hpp"
#include "view_directory.hpp"

namespace tp::viewer {

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// JSON inside <script>: "</" would end the element early.
std::string scriptSafe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

bool isTrialTrajectory(const std::string& relative) {
  return isTrialFile(relative) && relative.size() > 15 &&
         relative.substr(relative.size() - 15) == "/trajectory.csv";
}

bool isTrialLayerFile(const std::string& relative) {
  return isTrialFile(relative) && relative.find("/view/") != std::string::npos;
}

}  // namespace

std::string decimateTrajectoryCsv(std::string_view csv, double hz) {
  if (hz <= 0) return std::string(csv);
  std::string out;
  std::size_t begin = 0;
  bool header = true;
  double next_t = -1e300;
  std::string_view last_row;
  bool last_kept = false;
  while (begin < csv.size()) {
    std::size_t end = csv.find('\n', begin);
    if (end == std::string_view::npos) end = csv.size();
    const std::string_view row = csv.substr(begin, end - begin);
    begin = end + 1;
    if (row.empty()) continue;
    if (header) {
      out.append(row).push_back('\n');
      header = false;
      continue;
    }
    const double t = std::strtod(std::string(row.substr(0, row.find(','))).c_str(), nullptr);
    last_row = row;
    last_kept = t >= next_t;
    if (last_kept) {
      out.append(row).push_back('\n');
      next_t = t + 1.0 / hz - 1e-9;
    }
  }
  if (!last_row.empty() && !last_kept) out.append(last_row).push_back('\n');
  return out;
}

std::string exportHtml(const fs::path& dir, std::string_view page, const ExportOptions& options) {
  ViewListing listing = listViewDirectory(dir);
  std::vector<std::string> files;
  for (const std::string& f : listing.files)
    if (options.trial_layers || !isTrialLayerFile(f)) files.push_back(f);
  listing.files = files;

  std::string data = "\n<script type=\"application/json\" id=\"tp-listing\">" +
                     scriptSafe(listingJson(listing).dump()) + "</script>\n";
  for (const std::string& f : files) {
    std::string bytes = readFile(dir / f);
    if (isTrialTrajectory(f)) bytes = decimateTrajectoryCsv(bytes, options.trial_trajectory_hz);
    // File names are checked by isViewerFile: no quotes or angle brackets can break out.
    data += "<script type=\"application/octet-stream\" data-tp-file=\"" + f +
            "\" data-encoding=\"gzip+base64\">" + base64Encode(gzipCompress(bytes)) + "</script>\n";
  }
  std::string html(page);
  const std::size_t body_end = html.rfind("</body>");
  html.insert(body_end == std::string::npos ? html.size() : body_end, data);
  return html;
}

}  // namespace tp::viewer
