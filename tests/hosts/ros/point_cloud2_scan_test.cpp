// PointCloud2 -> cloud: what a message says about its own layout is checked before a byte is
// read, and points are read back exactly as a hand-laid buffer holds them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "point_cloud2_scan.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {
namespace {

sensor_msgs::PointField field(const std::string& name, std::uint32_t offset, std::uint8_t type) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}

// An organised 2 x 3 cloud of (x, intensity, y, z) with doubles for x/y/z and 8 bytes of row
// padding: the layout of a driver that is not ours.
sensor_msgs::PointCloud2 paddedDoubleCloud() {
  sensor_msgs::PointCloud2 m;
  m.height = 2;
  m.width = 3;
  m.fields = {field("x", 0, sensor_msgs::PointField::FLOAT64),
              field("intensity", 8, sensor_msgs::PointField::FLOAT32),
              field("y", 12, sensor_msgs::PointField::FLOAT64),
              field("z", 20, sensor_msgs::PointField::FLOAT64)};
  m.point_step = 28;
  m.row_step = 3 * 28 + 8;
  m.data.assign(2 * m.row_step, 0xAB);
  for (std::uint32_t r = 0; r < 2; ++r)
    for (std::uint32_t i = 0; i < 3; ++i) {
      std::uint8_t* p = m.data.data() + r * m.row_step + i * m.point_step;
      const double x = 10.0 * r + i + 0.125, y = -double(i) - 0.5, z = 0.25 * r;
      std::memcpy(p, &x, 8);
      std::memcpy(p + 12, &y, 8);
      std::memcpy(p + 20, &z, 8);
    }
  return m;
}

TEST(PointCloud2Scan, ReadsDoublesAcrossPaddedRowsInRowOrder) {
  const rgator::CloudLoad c = cloudFromPointCloud2(paddedDoubleCloud(), "/points #0");
  ASSERT_EQ(c.scan.cloud.size(), 6u);
  EXPECT_EQ(c.non_finite, 0u);
  EXPECT_FLOAT_EQ(c.scan.cloud[4].x, 11.125f);
  EXPECT_FLOAT_EQ(c.scan.cloud[4].y, -1.5f);
  EXPECT_FLOAT_EQ(c.scan.cloud[4].z, 0.25f);
  EXPECT_FLOAT_EQ(c.scan.cloud[2].x, 2.125f);
}

TEST(PointCloud2Scan, DropsAndCountsPointsWithANonFiniteCoordinate) {
  sensor_msgs::PointCloud2 m = paddedDoubleCloud();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::memcpy(m.data.data() + 0 * 28 + 12, &nan, 8);               // point 0: y
  std::memcpy(m.data.data() + m.row_step + 2 * 28 + 20, &inf, 8);  // point 5: z
  const rgator::CloudLoad c = cloudFromPointCloud2(m, "/points #1");
  EXPECT_EQ(c.scan.cloud.size(), 4u);
  EXPECT_EQ(c.non_finite, 2u);
  for (const pcl::PointXYZ& p : c.scan.cloud) EXPECT_TRUE(std::isfinite(p.y) && std::isfinite(p.z));
}

TEST(PointCloud2Scan, TheExportsLayoutRoundTrips) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 50; ++i) cloud.push_back(pcl::PointXYZ(0.1f * i, -0.3f * i, 1e-3f * i * i));
  const rgator::CloudLoad c = cloudFromPointCloud2(pointCloud2From(cloud), "x");
  ASSERT_EQ(c.scan.cloud.size(), cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_EQ(c.scan.cloud[i].x, cloud[i].x);
    EXPECT_EQ(c.scan.cloud[i].y, cloud[i].y);
    EXPECT_EQ(c.scan.cloud[i].z, cloud[i].z);
  }
}

void expectRefused(const sensor_msgs::PointCloud2& m, const std::string& words) {
  try {
    cloudFromPointCloud2(m, "/points #7 (stamp 1.5 s)");
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/points #7 (stamp 1.5 s)"), std::string::npos) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

TEST(PointCloud2Scan, ALayoutThatDoesNotHoldItsPointsIsRefusedBeforeReading) {
  sensor_msgs::PointCloud2 short_data = paddedDoubleCloud();
  short_data.data.resize(short_data.data.size() - 9);  // the last point's z is cut
  expectRefused(short_data, "bytes of data");

  sensor_msgs::PointCloud2 narrow_rows = paddedDoubleCloud();
  narrow_rows.row_step = 3 * 28 - 1;
  expectRefused(narrow_rows, "row_step");

  sensor_msgs::PointCloud2 field_past_point = paddedDoubleCloud();
  field_past_point.fields[3].offset = 24;  // z would end at 32 > point_step 28
  expectRefused(field_past_point, "ends past point_step");

  sensor_msgs::PointCloud2 huge = paddedDoubleCloud();
  huge.width = 1u << 20;
  huge.height = 1u << 20;
  expectRefused(huge, "at most 10^8");
}

TEST(PointCloud2Scan, FieldsItCannotReadAreNamed) {
  sensor_msgs::PointCloud2 no_z = paddedDoubleCloud();
  no_z.fields.pop_back();
  expectRefused(no_z, "no field z");

  sensor_msgs::PointCloud2 ints = paddedDoubleCloud();
  ints.fields[0].datatype = sensor_msgs::PointField::INT32;
  expectRefused(ints, "field x has datatype 5");

  sensor_msgs::PointCloud2 vector_field = paddedDoubleCloud();
  vector_field.fields[2].count = 3;
  expectRefused(vector_field, "field y has count 3");

  sensor_msgs::PointCloud2 big_endian = paddedDoubleCloud();
  big_endian.is_bigendian = true;
  expectRefused(big_endian, "big-endian");
}

TEST(PointCloud2Scan, AnEmptyCloudIsNoErrorJustNoPoints) {
  sensor_msgs::PointCloud2 m = paddedDoubleCloud();
  m.height = 0;
  m.data.clear();
  const rgator::CloudLoad c = cloudFromPointCloud2(m, "/points #2");
  EXPECT_TRUE(c.scan.cloud.empty());
  EXPECT_EQ(c.non_finite, 0u);
}

}  // namespace
}  // namespace tp::ros1
