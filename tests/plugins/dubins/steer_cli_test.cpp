// tplan steer / tplan primitives, end to end through the installed plugins.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "tp/motion/lattice_file.hpp"

namespace tp {
namespace {

using nlohmann::json;

std::string steerConfig(const std::string& name) {
  return test::sourceDir() + "/configs/primitives/" + name;
}

TEST(SteerCommand, JsonHasTheWordSegmentsAndPosesEvery5cm) {
  for (const char* cfg : {"dubins.yaml", "reeds_shepp.yaml", "bicycle_rgator.yaml"}) {
    const auto r = test::runCommand(std::string(TP_TPLAN) + " steer " + steerConfig(cfg) +
                                    " --from 1,2,0.5 --to -3,4.5,2.5 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_GT(j["turning_radius_m"].get<double>(), 0.0);
    EXPECT_FALSE(j["word"].get<std::string>().empty());
    double total = 0.0;
    for (const auto& s : j["segments"]) {
      EXPECT_TRUE(s.contains("type"));
      total += std::abs(s["length_m"].get<double>());
    }
    EXPECT_NEAR(total, j["length_m"].get<double>(), 1e-9);
    const auto& poses = j["poses"];
    ASSERT_GE(poses.size(), 2u);
    for (std::size_t i = 1; i < poses.size(); ++i)
      EXPECT_LE(poses[i]["s"].get<double>() - poses[i - 1]["s"].get<double>(), 0.05 + 1e-12);
    EXPECT_NEAR(poses.back()["x"].get<double>(), -3.0, 1e-9);
    EXPECT_NEAR(poses.back()["y"].get<double>(), 4.5, 1e-9);
  }
}

TEST(SteerCommand, TextAndBadInput) {
  const auto ok = test::runCommand(std::string(TP_TPLAN) + " steer " + steerConfig("dubins.yaml") +
                                   " --from 0,0,0 --to 3,4,1.57");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("dubins (R_min 0.5 m, forward only)"), std::string::npos) << ok.out;
  const auto bad = test::runCommand(std::string(TP_TPLAN) + " steer " + steerConfig("dubins.yaml") +
                                    " --from 0,0 --to 3,4,1.57");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--from '0,0': expected X,Y,YAW"), std::string::npos) << bad.err;
  // Finite but absurd: a Dubins straight of 1e300 m would print as inf.
  const auto far = test::runCommand(std::string(TP_TPLAN) + " steer " + steerConfig("dubins.yaml") +
                                    " --from 0,0,0 --to 1e300,1e300,1");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.err.find("--to '1e300,1e300,1': X = 1e+300 m is out of range; allowed [-1e9, "
                         "1e9] m"),
            std::string::npos)
      << far.err;
  test::TempDir dir;
  const auto none =
      dir.write("c.yaml", "vehicle:\n  include: " + test::sourceDir() +
                              "/configs/vehicles/jackal.yaml\nmap:\n  type: synthetic\n"
                              "  cells_x: 4\n  cells_y: 4\n  resolution_m: 1\n");
  const auto missing = test::runCommand(std::string(TP_TPLAN) + " steer " + none.string() +
                                        " --from 0,0,0 --to 1,0,0");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no primitives: section"), std::string::npos) << missing.err;
}

TEST(PrimitivesCommand, WritesNativeAndSmacFilesThatReadBack) {
  test::TempDir dir;
  for (const char* format : {"native", "smac"}) {
    const auto out = dir / (std::string(format) + ".json");
    const auto r =
        test::runCommand(std::string(TP_TPLAN) + " primitives " + steerConfig("reeds_shepp.yaml") +
                         " --out " + out.string() + " --format " + format);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const LatticeFile file = readLatticeFile(out);
    EXPECT_EQ(file.primitives.size(), 32u * 5u);
    EXPECT_EQ(std::string(toString(file.format)), format);
  }
  const auto bad =
      test::runCommand(std::string(TP_TPLAN) + " primitives " + steerConfig("dubins.yaml") +
                       " --out " + (dir / "nodir" / "x.json").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "nodir"));
}

}  // namespace
}  // namespace tp
