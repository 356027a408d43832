#include "view_directory.hpp"

#include <gtest/gtest.h>

#include "tp/diagnostics.hpp"
#include "viewer_test_dirs.hpp"

namespace tp::viewer {
namespace {

TEST(ViewDirectory, ARunListsItsDataFilesOnly) {
  test::TempDir dir;
  test_dirs::makeRun(dir.path());
  const ViewListing l = listViewDirectory(dir.path());
  EXPECT_EQ(l.kind, ViewKind::run);
  EXPECT_EQ(l.name, dir.path().filename().string());
  // Sorted; no PNG, nothing from the hidden staging directory.
  const std::vector<std::string> expected{"summary.json", "trajectory.csv",
                                          "view/layers/truth.elevation.u16", "view/manifest.json"};
  EXPECT_EQ(l.files, expected);
  const nlohmann::json j = listingJson(l);
  EXPECT_EQ(j["kind"], "run");
  EXPECT_EQ(j["format_version"], 1);
}

TEST(ViewDirectory, ABenchIsKnownByItsPlannersOrTrials) {
  test::TempDir dir;
  test_dirs::makeBench(dir.path());
  const ViewListing l = listViewDirectory(dir.path());
  EXPECT_EQ(l.kind, ViewKind::bench);
  EXPECT_NE(std::find(l.files.begin(), l.files.end(), "runs/0-0-vd_rrt_star/view/manifest.json"),
            l.files.end());
  EXPECT_NE(std::find(l.files.begin(), l.files.end(), "trials.csv"), l.files.end());
}

TEST(ViewDirectory, AnythingElseIsBadInputThatSaysWhatWasExpected) {
  test::TempDir dir;
  dir.write("notes.txt", "hello");
  try {
    listViewDirectory(dir.path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tplan run --out"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tplan bench --out"), std::string::npos) << e.what();
  }
  EXPECT_THROW(listViewDirectory(dir / "missing"), InputError);
}

TEST(ViewDirectory, OnlyPlainDataFileNamesBelowTheRootAreViewerFiles) {
  EXPECT_TRUE(isViewerFile("summary.json"));
  EXPECT_TRUE(isViewerFile("runs/3-1-vd_rrt_star/view/layers/belief.c_total.u16"));
  EXPECT_FALSE(isViewerFile(""));
  EXPECT_FALSE(isViewerFile("/etc/passwd.json"));
  EXPECT_FALSE(isViewerFile("../summary.json"));
  EXPECT_FALSE(isViewerFile("view/../../x.json"));
  EXPECT_FALSE(isViewerFile(".hidden/summary.json"));
  EXPECT_FALSE(isViewerFile("view//manifest.json"));
  EXPECT_FALSE(isViewerFile("plans.png"));
  EXPECT_FALSE(isViewerFile("a\"b.json"));
  EXPECT_FALSE(isViewerFile("a<b.json"));
  EXPECT_FALSE(isViewerFile("a\\..\\b.json"));
  EXPECT_FALSE(isViewerFile("a/b/c/d/e/f/g.json"));  // deeper than any layout the hosts write
  EXPECT_TRUE(isTrialFile("runs/x/summary.json"));
  EXPECT_FALSE(isTrialFile("summary.json"));
}

}  // namespace
}  // namespace tp::viewer
