#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "tp/diagnostics.hpp"
#include "tp/motion/lattice_file.hpp"
#include "tp/motion/lattice_generator.hpp"

namespace tp {
namespace {

using nlohmann::json;

void expectSamePrimitives(const StateLattice& a, const StateLattice& b, double tol) {
  ASSERT_EQ(a.primitives().size(), b.primitives().size());
  EXPECT_NEAR(a.resolution(), b.resolution(), 1e-12);
  ASSERT_EQ(a.headings().size(), b.headings().size());
  for (int i = 0; i < a.headings().size(); ++i)
    EXPECT_NEAR(a.headings().angle(i), b.headings().angle(i), 1e-12);
  for (std::size_t i = 0; i < a.primitives().size(); ++i) {
    const auto &p = a.primitives()[i], &q = b.primitives()[i];
    EXPECT_EQ(p.start_heading, q.start_heading);
    EXPECT_EQ(p.end_heading, q.end_heading);
    EXPECT_EQ(p.dx, q.dx);
    EXPECT_EQ(p.dy, q.dy);
    ASSERT_EQ(p.motion.segments.size(), q.motion.segments.size()) << i;
    for (std::size_t k = 0; k < p.motion.segments.size(); ++k) {
      EXPECT_EQ(p.motion.segments[k].type, q.motion.segments[k].type);
      EXPECT_NEAR(p.motion.segments[k].length, q.motion.segments[k].length, tol);
      EXPECT_NEAR(p.motion.segments[k].curvature, q.motion.segments[k].curvature, tol);
    }
  }
}

TEST(LatticeFile, NativeRoundTripsExactly) {
  test::TempDir dir;
  const StateLattice lattice = generateLattice({0.5, 32, 2}, 3.06, true);
  writeLatticeFile(lattice, "reeds_shepp", dir / "lattice.json", LatticeFileFormat::native);
  const LatticeFile file = readLatticeFile(dir / "lattice.json");
  EXPECT_EQ(file.format, LatticeFileFormat::native);
  EXPECT_EQ(file.generator, "reeds_shepp");
  EXPECT_EQ(file.primitives.size(), lattice.primitives().size() / 2);  // forward ones only
  expectSamePrimitives(lattice, latticeFromFile(file, 3.06, true), 0.0);
}

TEST(LatticeFile, SmacRoundTrips) {
  test::TempDir dir;
  for (bool reverse : {false, true}) {
    const StateLattice lattice = generateLattice({0.05, 16, 2}, 0.5, reverse);
    writeLatticeFile(lattice, "dubins", dir / "smac.json", LatticeFileFormat::smac);
    const LatticeFile file = readLatticeFile(dir / "smac.json");
    EXPECT_EQ(file.format, LatticeFileFormat::smac);
    EXPECT_EQ(file.generator, "ackermann");
    EXPECT_TRUE(file.notes.empty());
    expectSamePrimitives(lattice, latticeFromFile(file, 0.5, reverse), 1e-12);
  }
}

TEST(LatticeFile, SmacFileHasTheFieldsSmacReads) {
  const StateLattice lattice = generateLattice({0.05, 16, 2}, 0.5, false);
  const json j = json::parse(formatLatticeFile(lattice, "dubins", LatticeFileFormat::smac));
  const json& meta = j.at("lattice_metadata");
  for (const char* key : {"motion_model", "turning_radius", "grid_resolution", "num_of_headings",
                          "heading_angles", "number_of_trajectories"})
    EXPECT_TRUE(meta.contains(key)) << key;
  EXPECT_EQ(meta["number_of_trajectories"], j["primitives"].size());
  for (const json& p : j["primitives"]) {
    for (const char* key :
         {"trajectory_id", "start_angle_index", "end_angle_index", "left_turn", "trajectory_radius",
          "trajectory_length", "arc_length", "straight_length", "poses"})
      EXPECT_TRUE(p.contains(key)) << key;
    EXPECT_NEAR(p["trajectory_length"].get<double>(),
                p["arc_length"].get<double>() + p["straight_length"].get<double>(), 1e-12);
    const json& last = p["poses"].back();
    const double yaw = last[2];
    EXPECT_GE(yaw, 0.0);
    EXPECT_LT(yaw, 2 * M_PI);
  }
}

// A file as Smac's Python generator writes it: 5 decimals, in-place rotations (diff) and
// sideways slides (omni) that a lattice bounded by a turning radius cannot use.
std::string smacLikeFile(const StateLattice& lattice) {
  json j = json::parse(formatLatticeFile(lattice, "x", LatticeFileFormat::smac));
  auto round5 = [](double v) { return std::round(v * 1e5) / 1e5; };
  for (json& p : j["primitives"]) {
    for (const char* key :
         {"trajectory_radius", "trajectory_length", "arc_length", "straight_length"})
      p[key] = round5(p[key].get<double>());
    for (json& pose : p["poses"]) pose = {round5(pose[0]), round5(pose[1]), pose[2]};
  }
  json spin = j["primitives"][0];
  spin["trajectory_length"] = spin["arc_length"] = spin["straight_length"] = 0.0;
  spin["trajectory_radius"] = 0.0;
  spin["end_angle_index"] = 1;
  spin["poses"] = json::array({{0.0, 0.0, 0.0}, {0.0, 0.0, 0.46365}});
  json slide = spin;
  slide["end_angle_index"] = 0;
  slide["trajectory_length"] = slide["straight_length"] = 0.05;
  slide["poses"] = json::array({{0.0, 0.05, 0.0}});
  j["primitives"].push_back(spin);
  j["primitives"].push_back(slide);
  j["lattice_metadata"]["number_of_trajectories"] = j["primitives"].size();
  return j.dump(2);
}

TEST(LatticeFile, ReadsSmacFilesWithRoundedNumbersAndSkipsWhatItCannotDrive) {
  const StateLattice lattice = generateLattice({0.05, 16, 2}, 0.5, false);
  const LatticeFile file = parseLatticeFile(smacLikeFile(lattice), "output.json");
  ASSERT_EQ(file.notes.size(), 2u);
  EXPECT_NE(file.notes[0].find("skipped 1 in-place rotations"), std::string::npos) << file.notes[0];
  EXPECT_NE(file.notes[1].find("skipped 1 sideways"), std::string::npos) << file.notes[1];
  const StateLattice back = latticeFromFile(file, 0.5, true);  // Smac reverses, so may we
  EXPECT_EQ(back.primitives().size(), 2 * lattice.primitives().size());
  EXPECT_EQ(back.notes(), file.notes);
}

std::string errorOf(const std::string& text, double r_min = 0.5) {
  try {
    latticeFromFile(parseLatticeFile(text, "bad.json"), r_min, false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LatticeFile, BadFilesGetOneClearError) {
  EXPECT_NE(errorOf("{\n  \"format\": \n}").find("bad.json:3:1: JSON syntax error"),
            std::string::npos)
      << errorOf("{\n  \"format\": \n}");
  EXPECT_NE(errorOf("{\"a\": 1}").find("not a lattice file"), std::string::npos);
  const StateLattice lattice = generateLattice({0.05, 16, 2}, 0.5, false);
  json smac = json::parse(formatLatticeFile(lattice, "x", LatticeFileFormat::smac));
  json missing = smac;
  missing["primitives"][3].erase("end_angle_index");
  EXPECT_NE(errorOf(missing.dump()).find("primitives[3]: missing field 'end_angle_index'"),
            std::string::npos)
      << errorOf(missing.dump());
  json off_grid = smac;
  off_grid["primitives"][2]["poses"].back()[0] = 0.1234;
  EXPECT_NE(errorOf(off_grid.dump()).find("not on the 0.05 m grid"), std::string::npos)
      << errorOf(off_grid.dump());
  json count = smac;
  count["lattice_metadata"]["num_of_headings"] = 15;
  EXPECT_NE(errorOf(count.dump()).find("num_of_headings is 15"), std::string::npos);
  // A file made for a tighter vehicle than ours.
  EXPECT_NE(errorOf(smac.dump(), 0.8).find("tighter than the minimum turning radius 0.8"),
            std::string::npos)
      << errorOf(smac.dump(), 0.8);
  json native = json::parse(formatLatticeFile(lattice, "dubins", LatticeFileFormat::native));
  native["primitives"][0]["segments"][0]["type"] = "Q";
  EXPECT_NE(
      errorOf(native.dump()).find("primitives[0].segments[0].type: 'Q' is not a segment type"),
      std::string::npos)
      << errorOf(native.dump());
  native = json::parse(formatLatticeFile(lattice, "dubins", LatticeFileFormat::native));
  native["version"] = 9;
  EXPECT_NE(errorOf(native.dump()).find("version 9 is not supported"), std::string::npos);
  EXPECT_THROW(readLatticeFile("/nonexistent/lattice.json"), InputError);
}

TEST(LatticeFile, WritingIsAtomic) {
  test::TempDir dir;
  const StateLattice lattice = generateLattice({0.5, 16, 2}, 1.0, false);
  EXPECT_THROW(writeLatticeFile(lattice, "dubins", dir / "missing-dir" / "l.json",
                                LatticeFileFormat::native),
               InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing-dir"));
}

}  // namespace
}  // namespace tp
