#include "html_export.hpp"

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <regex>

#include "byte_encoding.hpp"
#include "viewer_test_dirs.hpp"

namespace tp::viewer {
namespace {

const char* kPage = "<!doctype html><html><head></head><body><main></main></body></html>\n";

// The files an exported page carries, decoded as the browser decodes them.
std::map<std::string, std::string> inlinedFiles(const std::string& html) {
  std::map<std::string, std::string> files;
  const std::regex element(
      "<script type=\"application/octet-stream\" data-tp-file=\"([^\"]+)\" "
      "data-encoding=\"gzip\\+base64\">([A-Za-z0-9+/=]*)</script>");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), element);
       it != std::sregex_iterator(); ++it)
    files[(*it)[1]] = gzipDecompress(base64Decode((*it)[2].str()));
  return files;
}

nlohmann::json listingOf(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"tp-listing\">";
  const std::size_t a = html.find(open) + open.size();
  return nlohmann::json::parse(html.substr(a, html.find("</script>", a) - a));
}

TEST(HtmlExport, ARunPageCarriesEveryViewerFileExactly) {
  test::TempDir dir;
  test_dirs::makeRun(dir.path());
  const std::string html = exportHtml(dir.path(), kPage);
  EXPECT_EQ(html.rfind("</body></html>"), html.size() - 15);  // the data goes inside the body
  const auto files = inlinedFiles(html);
  ASSERT_EQ(files.size(), 4u);
  for (const auto& [name, bytes] : files) EXPECT_EQ(bytes, test_dirs::readText(dir / name)) << name;
  const nlohmann::json listing = listingOf(html);
  EXPECT_EQ(listing["kind"], "run");
  EXPECT_EQ(listing["files"].size(), 4u);
  EXPECT_EQ(html.find("</script>\"}"), std::string::npos);  // escaped in the JSON, not raw
}

TEST(HtmlExport, ABenchPageThinsItsTrialsUnlessAskedNotTo) {
  test::TempDir dir;
  test_dirs::makeBench(dir.path());
  const auto thin = inlinedFiles(exportHtml(dir.path(), kPage));
  EXPECT_EQ(thin.count("runs/0-0-vd_rrt_star/view/manifest.json"), 0u);
  ASSERT_EQ(thin.count("runs/0-0-vd_rrt_star/trajectory.csv"), 1u);
  // 3 s at 100 Hz thinned to 2 Hz: the header, t = 0.01, 0.51, ..., 2.51 and the last row.
  const std::string& csv = thin.at("runs/0-0-vd_rrt_star/trajectory.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6 + 1);
  EXPECT_EQ(thin.at("trials.csv"), test_dirs::readText(dir / "trials.csv"));

  ExportOptions all;
  all.trial_layers = true;
  all.trial_trajectory_hz = 0;
  const auto full = inlinedFiles(exportHtml(dir.path(), kPage, all));
  EXPECT_EQ(full.count("runs/0-0-vd_rrt_star/view/manifest.json"), 1u);
  EXPECT_EQ(full.at("runs/0-0-vd_rrt_star/trajectory.csv"),
            test_dirs::readText(dir / "runs/0-0-vd_rrt_star/trajectory.csv"));
}

TEST(HtmlExport, DecimationKeepsTheHeaderTheEndsAndTheRate) {
  const std::string csv = "t_s,x\n0.0,a\n0.1,b\n0.2,c\n0.3,d\n0.35,e\n";
  EXPECT_EQ(decimateTrajectoryCsv(csv, 5.0), "t_s,x\n0.0,a\n0.2,c\n0.35,e\n");
  EXPECT_EQ(decimateTrajectoryCsv(csv, 0.0), csv);
  EXPECT_EQ(decimateTrajectoryCsv("t_s,x\n", 2.0), "t_s,x\n");
}

}  // namespace
}  // namespace tp::viewer
