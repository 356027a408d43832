// Configs that ask for absurd sizes are refused by `tplan validate` (exit code 2) with the
// parameter, its allowed range and unit named, before anything is allocated
// (docs/reliability.md, Limits).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "test_support.hpp"

namespace tp::fault {
namespace {

using ::testing::HasSubstr;

std::string defaultConfig() {
  std::ifstream in(test::sourceDir() + "/configs/default.yaml");
  std::stringstream s;
  s << in.rdbuf();
  // The copy lives elsewhere: its includes must still find configs/.
  return std::regex_replace(s.str(), std::regex("include: vehicles/"),
                            "include: " + test::sourceDir() + "/configs/vehicles/");
}

// default.yaml with `from` replaced by `to` (which must occur), validated.
test::CommandResult validateEdited(const std::string& from, const std::string& to,
                                   const std::string& appended = "") {
  std::string text = defaultConfig();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  test::TempDir dir;
  const auto file = dir.write("limits.yaml", text + appended);
  return test::runCommand(std::string(TP_TPLAN) + " validate " + file.string());
}

TEST(Limits, TheDefaultConfigItselfValidates) {
  const auto r = validateEdited("seed: 1", "seed: 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(Limits, AMillionByAMillionCellMapIsRefusedPerAxis) {
  const auto r =
      validateEdited("cells_x: 1024\n  cells_y: 1024", "cells_x: 1000000\n  cells_y: 1000000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("map (synthetic).cells_x: 1000000 is out of range; allowed "
                               "[1, 32768]"));
  EXPECT_THAT(r.err, HasSubstr("map (synthetic).cells_y: 1000000 is out of range"));
}

// Each axis within its range, the product far beyond what a map may hold.
TEST(Limits, AMapOfTooManyCellsIsRefusedAtValidationNamingBothAxes) {
  const auto r =
      validateEdited("cells_x: 1024\n  cells_y: 1024", "cells_x: 32768\n  cells_y: 32768");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("cells_x * cells_y = 1073741824 cells is beyond the limit; "
                               "allowed [1, 67108864] cells"));
}

TEST(Limits, ANegativeCellSizeIsRefused) {
  const auto r = validateEdited("resolution_m: 0.1\n", "resolution_m: -0.1\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("map (synthetic).resolution_m: -0.1 m is out of range; allowed "
                               "[0.001, 1000] m"));
}

TEST(Limits, AZeroCellSizeIsRefused) {
  const auto r = validateEdited("resolution_m: 0.1\n", "resolution_m: 0\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("map (synthetic).resolution_m: 0 m is out of range"));
}

TEST(Limits, AHundredThousandHeadingsAreRefused) {
  const auto r = validateEdited("heading_bins: 16", "heading_bins: 100000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("primitives (dubins).heading_bins: 100000 is out of range; "
                               "allowed [8, 64]"));
}

TEST(Limits, ALatticeOfAbsurdResolutionIsRefused) {
  const auto r = validateEdited("lattice_resolution_m: 0.5", "lattice_resolution_m: 0.0001");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("primitives (dubins).lattice_resolution_m: 0.0001 m is out of "
                               "range; allowed [0.01, 10] m"));
}

TEST(Limits, AnAbsurdLidarChannelCountIsRefused) {
  const auto r = validateEdited("seed: 1", "seed: 1", "lidar:\n  channels: 100000\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("lidar.channels: 100000 is out of range; allowed [1, 128]"));
}

// Found by this test (docs/reliability.md): 128 channels x 270 deg / 0.01 deg = 3.5e6 rays a
// scan passed validation; lidar_params.cpp now limits the rays per scan to 2^20.
TEST(Limits, AnAbsurdLidarRayCountIsRefused) {
  const auto r = validateEdited("seed: 1", "seed: 1",
                                "lidar:\n  channels: 128\n  horizontal_resolution_deg: 0.01\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("3456000 rays a scan, beyond the limit of 1048576"));
}

// A DEM resampled to a tiny cell size would be a huge grid: refused from the raster's header
// before a cell is allocated, naming resolution_m and the limit.
TEST(Limits, AFilesMapResampledToAbsurdCellsIsRefusedBeforeAllocation) {
  const auto dem = test::sharedDataDir() / "dem" / "west_bijou_gully.asc";
  if (!std::filesystem::exists(dem)) GTEST_SKIP() << "no " << dem;
  test::TempDir dir;
  const auto file = dir.write("files.yaml", "vehicle: {include: " + test::sourceDir() +
                                                "/configs/vehicles/jackal.yaml}\n"
                                                "map: {type: files, elevation: " +
                                                dem.string() +
                                                ", resolution_m: 0.0001}\n"
                                                "start: [10, 10, 0]\ngoal: [20, 20, 0]\n");
  const auto r = test::runCommand(std::string(TP_TPLAN) + " costmap " + file.string() + " --out " +
                                  (dir / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("resolution_m 0.000100 m"));
  EXPECT_THAT(r.err, HasSubstr("allowed [1, 67108864] cells"));
}

}  // namespace
}  // namespace tp::fault
