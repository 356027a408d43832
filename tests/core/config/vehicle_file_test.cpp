#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "tp/config/vehicle_file.hpp"

namespace tp {
namespace {

TEST(VehicleFile, TheShippedVehiclesLoad) {
  const Vehicle jackal = loadVehicleFile(test::sourceDir() + "/configs/vehicles/jackal.yaml");
  EXPECT_EQ(jackal.drive, DriveType::differential);
  EXPECT_DOUBLE_EQ(jackal.wheel_radius_m, 0.098);
  EXPECT_NEAR(jackal.wheelLoadN(), 17.0 * 9.80665 / 4, 1e-12);
  const Vehicle rgator = loadVehicleFile(test::sourceDir() + "/configs/vehicles/rgator.yaml");
  EXPECT_EQ(rgator.drive, DriveType::ackermann);
  EXPECT_EQ(rgator.wheels, 6);
  EXPECT_NEAR(rgator.min_turning_radius_m, 1.87 / std::tan(0.55), 1e-12);  // derived R_min
}

TEST(VehicleFile, ProblemsAreReportedWithPositions) {
  test::TempDir dir;
  const auto file = dir.write("car.yaml", "name: car\ndrive: tracked\nmass_kg: 0\n");
  try {
    loadVehicleFile(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("car.yaml:2:8: vehicle.drive: 'tracked' is not allowed"));
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr("car.yaml:3:10: vehicle.mass_kg: 0 kg is out of range"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("missing required key 'wheels'"));
  }
}

}  // namespace
}  // namespace tp
