// The serialized-cloud gate: a cloud as roscpp writes it passes and deserializes; a count prefix
// that claims more than the bytes left (what made roscpp allocate gigabytes) is refused by name
// before roscpp sees it.
#include <gtest/gtest.h>

#include <ros/serialization.h>
#include <sensor_msgs/PointCloud2.h>
#include <cstring>
#include <vector>

#include "point_cloud2_gate.hpp"
#include "tp/diagnostics.hpp"

namespace tp::ros1 {
namespace {

sensor_msgs::PointCloud2 twoFieldCloud() {
  sensor_msgs::PointCloud2 m;
  m.header.frame_id = "velodyne";
  m.height = 1;
  m.width = 4;
  for (const char* name : {"x", "y"}) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = m.fields.size() * 4;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.point_step = 8;
  m.row_step = 32;
  m.data.assign(32, 7);
  m.is_dense = true;
  return m;
}

std::vector<std::uint8_t> serialized(const sensor_msgs::PointCloud2& m) {
  std::vector<std::uint8_t> bytes(ros::serialization::serializationLength(m));
  ros::serialization::OStream out(bytes.data(), std::uint32_t(bytes.size()));
  ros::serialization::serialize(out, m);
  return bytes;
}

void putU32(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) bytes[at + k] = std::uint8_t(v >> (8 * k));
}

void expectRefused(const std::vector<std::uint8_t>& bytes, const std::string& words) {
  try {
    checkSerializedPointCloud2(bytes.data(), bytes.size(), "cloud.bag: /points");
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cloud.bag: /points: a corrupt sensor_msgs/PointCloud2"), std::string::npos)
        << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

TEST(PointCloud2Gate, ACloudAsRoscppWritesItPassesAndReadsBack) {
  const sensor_msgs::PointCloud2 m = twoFieldCloud();
  const std::vector<std::uint8_t> bytes = serialized(m);
  EXPECT_NO_THROW(checkSerializedPointCloud2(bytes.data(), bytes.size(), "here"));
  sensor_msgs::PointCloud2 back;
  ros::serialization::IStream in(const_cast<std::uint8_t*>(bytes.data()),
                                 std::uint32_t(bytes.size()));
  ros::serialization::deserialize(in, back);
  EXPECT_EQ(back.fields.size(), 2u);
  EXPECT_EQ(back.data, m.data);
}

TEST(PointCloud2Gate, CountsThatClaimMoreThanTheBytesLeftAreRefusedByName) {
  const std::vector<std::uint8_t> good = serialized(twoFieldCloud());
  // Header: seq, stamp (12 bytes), frame_id "velodyne" (4 + 8); height, width (8).
  const std::size_t fields_at = 12 + 4 + 8 + 8;
  std::vector<std::uint8_t> bad = good;
  putU32(bad, fields_at, 0x7fffffffu);
  expectRefused(bad, "fields claims 2147483647 entries at byte 32");

  // Two fields of 4 + 1 name bytes + 9; then is_bigendian, point_step, row_step (9).
  const std::size_t data_at = fields_at + 4 + 2 * (4 + 1 + 9) + 9;
  bad = good;
  putU32(bad, data_at, 1u << 31);
  expectRefused(bad, "data needs 2147483648 bytes");

  bad = good;
  putU32(bad, 12, 1000);  // frame_id
  expectRefused(bad, "header.frame_id needs 1000 bytes at byte 16");

  bad.assign(good.begin(), good.end() - 1);  // no is_dense
  expectRefused(bad, "is_dense needs 1 bytes");
  expectRefused({}, "header.seq and header.stamp needs 12 bytes at byte 0");
}

}  // namespace
}  // namespace tp::ros1
