#include "path_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_world.hpp"
#include "tp/geometry/arc_motion.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "vehicle_kinematics.hpp"

namespace tp::sim {
namespace {

struct Drive {
  std::vector<VehicleState> states;
  std::vector<FollowState> follow;
  bool arrived = false;
};

Drive drive(const Vehicle& v, const Path& path, Pose2 start, double max_time_s = 60.0) {
  const FollowerParams params;
  PathFollower follower(params, v.speed_mps);
  const VehicleKinematics kin(v, {params.acceleration_mps2, params.steering_rate_radps});
  VehicleState s;
  s.pose = start;
  Drive d;
  const double dt = 0.01;
  for (double t = 0; t < max_time_s; t += dt) {
    FollowState f;
    const DriveCommand c = follower.command(path, s, &f);
    d.follow.push_back(f);
    if (f.arrived) {
      d.arrived = true;
      break;
    }
    s = kin.step(s, c, dt);
    d.states.push_back(s);
  }
  return d;
}

// Segments as (curvature, signed length).
Path pathOf(Pose2 start, std::vector<std::pair<double, double>> segments) {
  Primitive p;
  p.start = start;
  for (auto [kappa, length] : segments)
    p.segments.push_back({kappa > 0 ? 'L' : kappa < 0 ? 'R' : 'S', kappa, length});
  return samplePrimitive(p, 0.05);
}

TEST(VehicleKinematics, ConstantCurvatureDrivesTheExactCircle) {
  const Vehicle v = test::jackal();
  const VehicleKinematics kin(v, {100.0, 1.0});  // acceleration high: full speed at once
  VehicleState s;
  const double kappa = 1.0;  // R = 1 m, inside R_min = 0.5 m
  for (int i = 0; i < 314; ++i) s = kin.step(s, {1.0, kappa}, 0.01);
  // After 3.14 m on a unit circle from the origin heading +x: near (0, 2), heading ~pi.
  const Pose2 exact = advanceAlongArc({0, 0, 0}, kappa, s.odometer_m);
  EXPECT_NEAR(s.pose.x, exact.x, 1e-9);
  EXPECT_NEAR(s.pose.y, exact.y, 1e-9);
  EXPECT_NEAR(s.odometer_m, 3.14 - 0.005, 1e-9);  // the first step accelerates from rest
  // A differential drive turns no tighter than R = T/2 (inner wheel at rest).
  const VehicleState tight = kin.step(VehicleState{}, {1.0, 10.0}, 0.01);
  EXPECT_DOUBLE_EQ(tight.curvature, 2.0 / v.track_m);
}

TEST(VehicleKinematics, AckermannSteeringMovesAtItsRate) {
  Vehicle v = test::jackal();
  v.drive = DriveType::ackermann;
  const VehicleKinematics kin(v, {1.0, 0.5});
  VehicleState s;
  s = kin.step(s, {1.0, 1.0}, 0.1);  // wants phi = atan(L), gets 0.05 rad
  EXPECT_NEAR(std::atan(s.curvature * v.wheelbase_m), 0.05, 1e-12);
  EXPECT_NEAR(s.speed_mps, 0.1, 1e-12);  // 1 m/s^2 for 0.1 s
  for (int i = 0; i < 100; ++i) s = kin.step(s, {1.0, 10.0}, 0.1);
  EXPECT_NEAR(s.curvature, 1.0 / v.min_turning_radius_m, 1e-12);  // no tighter than R_min
}

TEST(PathFollower, SettlesOntoACurvedPathAndArrives) {
  const Vehicle v = test::jackal();
  const Path path = pathOf({2, 2, 0}, {{2.0, 1.0}, {0.0, 3.0}, {-2.0, 1.5}, {0.0, 2.0}});
  const Drive d = drive(v, path, {2.0, 2.15, 0.0});  // 15 cm left of the path
  ASSERT_TRUE(d.arrived);
  EXPECT_LT((d.states.back().pose.position() - path.back().pose.position()).norm(), 0.25);
  double late = 0;
  for (std::size_t i = d.follow.size() / 3; i < d.follow.size(); ++i)
    late = std::max(late, std::abs(d.follow[i].cross_track_m));
  EXPECT_LT(late, 0.03);  // on the path after the first third, arcs at R = 0.5 m included
  EXPECT_NEAR(d.follow.front().cross_track_m, 0.15, 1e-3);
}

TEST(PathFollower, DrivesBackwardsThroughACusp) {
  const Vehicle v = test::jackal();
  // Forward 2 m, then back 1.5 m turning: a three-point-turn's first two legs.
  const Path path = pathOf({2, 2, 0}, {{0.0, 2.0}, {1.0, -1.5}});
  const Drive d = drive(v, path, {2, 2, 0});
  ASSERT_TRUE(d.arrived);
  const Eigen::Vector2d cusp(4.0, 2.0);
  double closest = 1e9;
  bool reversed = false;
  for (const auto& s : d.states) {
    closest = std::min(closest, (s.pose.position() - cusp).norm());
    reversed = reversed || s.speed_mps < -0.1;
  }
  EXPECT_LT(closest, 0.05);
  EXPECT_TRUE(reversed);
  EXPECT_LT((d.states.back().pose.position() - path.back().pose.position()).norm(), 0.25);
}

TEST(PathFollower, AnAckermannVehicleFollowsWithinAFewCentimetres) {
  Vehicle v = test::jackal();
  v.drive = DriveType::ackermann;
  v.min_turning_radius_m = 1.0;
  const Path path = pathOf({2, 2, 0}, {{0.0, 2.0}, {1.0, 1.5}, {0.0, 3.0}});
  const Drive d = drive(v, path, {2, 2, 0});
  ASSERT_TRUE(d.arrived);
  double worst = 0;
  for (const auto& f : d.follow) worst = std::max(worst, std::abs(f.cross_track_m));
  EXPECT_LT(worst, 0.1);  // the steering-rate limit delays each curvature step
}

TEST(PathFollower, AnEmptyPathMeansStop) {
  PathFollower f({}, 1.0);
  FollowState st;
  const DriveCommand c = f.command({}, VehicleState{}, &st);
  EXPECT_TRUE(st.arrived);
  EXPECT_EQ(c.speed_mps, 0.0);
}

}  // namespace
}  // namespace tp::sim
