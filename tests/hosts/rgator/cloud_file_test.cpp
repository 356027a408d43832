// PCD clouds from other sources (../shared/data/lidar), read through PCL (LAS: las_file_test).
#include "cloud_file.hpp"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "replay_fixtures.hpp"
#include "test_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp::rgator {
namespace {

namespace fs = std::filesystem;

using test::lidarData;

void expectInputError(const fs::path& file, const std::string& text) {
  try {
    readCloudFile(file);
    FAIL() << "no InputError for " << file;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find(text), std::string::npos) << what;
  }
}

TEST(CloudFile, ReadsARealAirborneAsciiPcd) {
  const fs::path file = lidarData("Topography_local.pcd");
  REQUIRE_SHARED_DATA(file);
  const CloudFile c = readCloudFile(file);
  // PROVENANCE.md: 73 403 points, x, y shifted into [0, 285.7] m, ground z 789.0-814.8 m.
  EXPECT_EQ(c.points_read, 73403u);
  EXPECT_EQ(c.cloud.size(), 73403u);
  EXPECT_EQ(c.non_finite, 0u);
  pcl::PointXYZ lo(INFINITY, INFINITY, INFINITY), hi(-INFINITY, -INFINITY, -INFINITY);
  for (const auto& p : c.cloud) {
    lo.x = std::min(lo.x, p.x), lo.y = std::min(lo.y, p.y), lo.z = std::min(lo.z, p.z);
    hi.x = std::max(hi.x, p.x), hi.y = std::max(hi.y, p.y), hi.z = std::max(hi.z, p.z);
  }
  EXPECT_GT(lo.x, -1.0f);
  EXPECT_LT(hi.x, 287.0f);
  EXPECT_GT(hi.x - lo.x, 280.0f);
  EXPECT_GT(hi.y - lo.y, 280.0f);
  EXPECT_GT(lo.z, 780.0f);
  EXPECT_LT(lo.z, 790.0f);
  EXPECT_GT(hi.z, 814.0f);
}

TEST(CloudFile, ReadsFloat64CoordinatesOfABinaryPcd) {
  const fs::path file = lidarData("autzen-utm.pcd");
  REQUIRE_SHARED_DATA(file);
  const CloudFile c = readCloudFile(file);
  EXPECT_EQ(c.cloud.size(), 1065u);  // PROVENANCE.md
  // Cross-check against PCL's own reading of the doubles through PCLPointCloud2.
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(file.string(), blob), 0);
  int x_offset = -1;
  for (const auto& f : blob.fields)
    if (f.name == "X" || f.name == "x") x_offset = int(f.offset);
  ASSERT_GE(x_offset, 0);
  double x0;
  std::memcpy(&x0, blob.data.data() + x_offset, sizeof x0);
  EXPECT_EQ(c.cloud[0].x, float(x0));
}

TEST(CloudFile, CorruptTruncatedAndFieldlessFilesNameTheFile) {
  tp::test::TempDir dir;
  const fs::path garbage = dir.write("garbage.pcd", "hello\nworld\n");
  expectInputError(garbage, "PCD");
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 100; ++i) c.push_back({float(i), 1.0f, 2.0f});
  const fs::path truncated = dir / "truncated.pcd";
  pcl::io::savePCDFileBinary(truncated.string(), c);
  fs::resize_file(truncated, fs::file_size(truncated) - 200);
  expectInputError(truncated, "PCD");
  const fs::path no_z = dir.write("no_z.pcd",
                                  "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\n"
                                  "WIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\n"
                                  "DATA ascii\n1 2\n");
  expectInputError(no_z, "no float32 or float64 field 'z'");
  expectInputError(dir.write("cloud.xyz", "1 2 3\n"), "unknown cloud format");
}

TEST(CloudFile, DropNonFiniteKeepsTheOthersInOrder) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 10; ++i) c.push_back({float(i), 0.0f, 0.0f});
  c[2].y = std::nanf("");
  c[7].z = -INFINITY;
  EXPECT_EQ(dropNonFinite(c), 2u);
  ASSERT_EQ(c.size(), 8u);
  const float want[] = {0, 1, 3, 4, 5, 6, 8, 9};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(c[i].x, want[i]);
  EXPECT_EQ(dropNonFinite(c), 0u);
}

}  // namespace
}  // namespace tp::rgator
