#include "lidar_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tp/diagnostics.hpp"

namespace tp::sim {
namespace {

// The InputError message of `p.validate()`, or "" when it passes.
std::string failure(const LidarParams& p) {
  try {
    p.validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LidarParams, SchemaDefaultsAreTheStructDefaultsAndValid) {
  const LidarParams d;
  const LidarParams p = LidarParams::fromParams(ParamValues::defaultsOf(LidarParams::schema()));
  EXPECT_EQ(p.channels, 16);
  EXPECT_EQ(p.vertical_fov_min_deg, -15);
  EXPECT_EQ(p.vertical_fov_max_deg, 15);
  EXPECT_EQ(p.horizontal_fov_deg, 270);
  EXPECT_EQ(p.horizontal_resolution_deg, 0.25);
  EXPECT_EQ(p.max_range_m, 30);
  EXPECT_EQ(p.min_range_m, d.min_range_m);
  EXPECT_EQ(p.rate_hz, 10);
  EXPECT_EQ(p.range_noise_sd_m, d.range_noise_sd_m);
  EXPECT_EQ(p.height_noise_sd_m, 0);
  EXPECT_EQ(p.dropout_probability, d.dropout_probability);
  EXPECT_EQ(p.mount_xyz_m, Eigen::Vector3d(0, 0, 0.35));
  EXPECT_EQ(failure(d), "");
  EXPECT_EQ(d.azimuthSteps(), 1080);
  EXPECT_EQ(d.rayCount(), 16 * 1080);
  EXPECT_DOUBLE_EQ(d.period_s(), 0.1);
}

TEST(LidarParams, ValuesComeFromTheSection) {
  ParamValues v = ParamValues::defaultsOf(LidarParams::schema());
  v.set("channels", std::int64_t(32));
  v.set("vertical_fov_deg", std::vector<double>{-25.0, 10.0});
  v.set("horizontal_fov_deg", 360.0);
  v.set("horizontal_resolution_deg", 0.2);
  v.set("height_noise_sd_m", 0.05);
  v.set("mount_xyz_m", std::vector<double>{0.1, -0.2, 1.5});
  const LidarParams p = LidarParams::fromParams(v);
  EXPECT_EQ(p.channels, 32);
  EXPECT_EQ(p.vertical_fov_min_deg, -25);
  EXPECT_EQ(p.vertical_fov_max_deg, 10);
  EXPECT_EQ(p.azimuthSteps(), 1800);
  EXPECT_EQ(p.height_noise_sd_m, 0.05);
  EXPECT_EQ(p.mount_xyz_m, Eigen::Vector3d(0.1, -0.2, 1.5));
}

// Every message names lidar.<parameter> and what would be allowed.
void expectFailure(const LidarParams& p, const std::string& name, const std::string& allowed) {
  const std::string what = failure(p);
  EXPECT_NE(what.find("lidar." + name + ":"), std::string::npos) << what;
  EXPECT_NE(what.find(allowed), std::string::npos) << what;
}

TEST(LidarParams, OutOfRangeFieldsNameTheParameterAndItsRange) {
  LidarParams p;
  p.channels = 0;
  expectFailure(p, "channels", "[1, 128]");
  p = {};
  p.vertical_fov_max_deg = 95;
  expectFailure(p, "vertical_fov_deg", "[-90, 90] deg");
  p = {};
  p.horizontal_fov_deg = 400;
  expectFailure(p, "horizontal_fov_deg", "[0.01, 360] deg");
  p = {};
  p.max_range_m = 0;
  expectFailure(p, "max_range_m", "[0.1, 1000] m");
  p = {};
  p.range_noise_sd_m = -0.01;
  expectFailure(p, "range_noise_sd_m", "[0, 1] m");
  p = {};
  p.height_noise_sd_m = 0.6;
  expectFailure(p, "height_noise_sd_m", "[0, 0.5] m");
  p = {};
  p.dropout_probability = 1.5;
  expectFailure(p, "dropout_probability", "[0, 1]");
  p = {};
  p.rate_hz = std::nan("");
  expectFailure(p, "rate_hz", "[0.1, 100] Hz");
  p = {};
  p.mount_xyz_m.z() = 20;
  expectFailure(p, "mount_xyz_m", "[-10, 10] m");
}

TEST(LidarParams, CrossFieldRulesNameTheParameters) {
  LidarParams p;
  p.horizontal_resolution_deg = 0.7;  // 270 / 0.7 = 385.7 steps
  expectFailure(p, "horizontal_resolution_deg", "whole number of steps");
  p = {};
  p.min_range_m = 30;
  expectFailure(p, "min_range_m", "< max_range_m (30 m)");
  p = {};
  p.vertical_fov_min_deg = 10;
  p.vertical_fov_max_deg = -10;
  expectFailure(p, "vertical_fov_deg", "min <= max");
  p = {};
  p.vertical_fov_min_deg = p.vertical_fov_max_deg = 2;
  expectFailure(p, "vertical_fov_deg", "channels > 1");
  p.channels = 1;  // a single ring at one elevation is fine
  EXPECT_EQ(failure(p), "");
}

TEST(LidarParams, FromParamsPointsAtTheYamlLocation) {
  ParamValues v = ParamValues::defaultsOf(LidarParams::schema());
  v.set("min_range_m", 40.0, SourceMark{"world.yaml", 12, 16});
  try {
    LidarParams::fromParams(v);
    FAIL() << "min_range_m 40 > max_range_m 30 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("world.yaml:12:16: lidar.min_range_m:", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace tp::sim
