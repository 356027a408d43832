// tplan view / export-html as a user runs them.
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"
#include "viewer_test_dirs.hpp"

namespace tp::viewer {
namespace {

const std::string kTplan = TP_TPLAN;

TEST(ViewerCli, ExportHtmlWritesOneFileWithTheData) {
  test::TempDir dir;
  test_dirs::makeRun(dir / "run");
  const auto r = test::runCommand(kTplan + " export-html " + (dir / "run").string() + " --out " +
                                  (dir / "run.html").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = test_dirs::readText(dir / "run.html");
  EXPECT_NE(html.find("id=\"tp-listing\""), std::string::npos);
  EXPECT_NE(html.find("data-tp-file=\"view/manifest.json\""), std::string::npos);
  EXPECT_NE(html.find("TerrainPlanner"), std::string::npos);  // the built page, not a stub
  EXPECT_FALSE(std::filesystem::exists(dir / "run.html.partial"));
}

TEST(ViewerCli, ExportHtmlDefaultsToViewerHtmlInTheDirectory) {
  test::TempDir dir;
  test_dirs::makeRun(dir / "run");
  ASSERT_EQ(test::runCommand(kTplan + " export-html " + (dir / "run").string()).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(dir / "run/viewer.html"));
}

TEST(ViewerCli, NotARunOrBenchIsExitTwoBeforeServing) {
  test::TempDir dir;
  dir.write("x.txt", "");
  const auto view = test::runCommand(kTplan + " view " + dir.path().string() + " --port 0");
  EXPECT_EQ(view.exit_code, 2);
  EXPECT_NE(view.err.find("not a run directory"), std::string::npos) << view.err;
  const auto exp = test::runCommand(kTplan + " export-html " + (dir / "missing").string());
  EXPECT_EQ(exp.exit_code, 2);
  EXPECT_NE(exp.err.find("no such directory"), std::string::npos) << exp.err;
}

}  // namespace
}  // namespace tp::viewer
