// The CRS helpers of core/src/io/crs.cpp, against the EPSG registry's own units (PROJ's
// database through GDAL).
#include "tp/io/crs.hpp"

#include <gtest/gtest.h>

#include "tp/diagnostics.hpp"

namespace tp {
namespace {

TEST(CrsLinearUnit, MetresFeetAndSurveyFeetAsTheRegistrySaysThem) {
  EXPECT_DOUBLE_EQ(crsLinearUnitMetres("EPSG:32611"), 1.0);             // UTM 11N
  EXPECT_DOUBLE_EQ(crsLinearUnitMetres("EPSG:2949"), 1.0);              // Quebec MTM 7
  EXPECT_DOUBLE_EQ(crsLinearUnitMetres("EPSG:2222"), 0.3048);           // Arizona East (ft)
  EXPECT_DOUBLE_EQ(crsLinearUnitMetres("EPSG:2927"), 1200.0 / 3937.0);  // Washington S (ftUS)
  EXPECT_DOUBLE_EQ(crsLinearUnitMetres(crsWktFromUserInput("EPSG:2222")), 0.3048);
}

TEST(CrsLinearUnit, DegreesAndNonsenseAreInputErrors) {
  try {
    crsLinearUnitMetres("EPSG:4326");
    FAIL() << "no InputError for a geographic CRS";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not projected"), std::string::npos) << e.what();
  }
  EXPECT_THROW(crsLinearUnitMetres("PROJCS[nonsense"), InputError);
}

}  // namespace
}  // namespace tp
