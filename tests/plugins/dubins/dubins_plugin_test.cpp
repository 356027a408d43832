#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tp/diagnostics.hpp"
#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/lattice_file.hpp"
#include "tp/motion/lattice_generator.hpp"
#include "tp/motion/state_lattice.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

class DubinsPluginTest : public ::testing::Test {
 protected:
  std::shared_ptr<PrimitiveSet> make(std::function<void(PluginContext&)> edit = {}) {
    registry_.addDirectory(test::pluginDir());
    auto set = registry_.create<PrimitiveSet>("dubins");
    PluginContext c;
    c.params = ParamValues::defaultsOf(registry_.find(PluginKind::primitive_set, "dubins")->params);
    c.vehicle.name = "test";
    c.vehicle.min_turning_radius_m = 0.8;
    if (edit) edit(c);
    set->configure(c);
    return set;
  }
  PluginRegistry registry_;
};

TEST_F(DubinsPluginTest, SteersWithTheVehiclesRadiusForwardOnly) {
  auto set = make();
  EXPECT_DOUBLE_EQ(set->turningRadius(), 0.8);
  EXPECT_FALSE(set->allowsReverse());
  const Pose2 a{1, 2, 0.3}, b{-4, 7, 2.0};
  const auto p = set->steer(a, b);
  ASSERT_TRUE(p);
  const Primitive expected = DubinsSolver(0.8).primitive(a, b);
  EXPECT_EQ(p->word, expected.word);
  EXPECT_DOUBLE_EQ(p->length(), expected.length());
  EXPECT_DOUBLE_EQ(set->distance(a, b), DubinsSolver(0.8).distance(a, b));
  for (const auto& s : p->segments) EXPECT_GE(s.length, 0.0);
}

TEST_F(DubinsPluginTest, OwnRadiusAndLatticeParameters) {
  auto set = make([](PluginContext& c) {
    c.params.set("turning_radius_m", 2.5);
    c.params.set("heading_bins", std::int64_t(32));
    c.params.set("lattice_resolution_m", 0.25);
  });
  EXPECT_DOUBLE_EQ(set->turningRadius(), 2.5);
  const StateLattice& lattice = set->lattice();
  EXPECT_EQ(lattice.headings().size(), 32);
  EXPECT_DOUBLE_EQ(lattice.resolution(), 0.25);
  EXPECT_EQ(lattice.primitives().size(), 32u * 5u);
  EXPECT_DOUBLE_EQ(lattice.minTurningRadius(), 2.5);
}

TEST_F(DubinsPluginTest, BadParametersGetOneClearError) {
  try {
    make([](PluginContext& c) { c.vehicle.min_turning_radius_m = 0.0; });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("turning_radius_m is 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make([](PluginContext& c) { c.params.set("heading_bins", std::int64_t(12)); }),
               InputError);
}

TEST_F(DubinsPluginTest, ReadsItsLatticeFromAFileRelativeToTheConfig) {
  test::TempDir dir;
  const StateLattice smac = generateLattice({0.05, 16, 2}, 1.0, false);
  writeLatticeFile(smac, "dubins", dir / "smac.json", LatticeFileFormat::smac);
  auto set = make([&](PluginContext& c) {
    c.config_dir = dir.path();
    c.params.set("lattice_file", std::string("smac.json"));
  });
  EXPECT_DOUBLE_EQ(set->lattice().resolution(), 0.05);
  EXPECT_EQ(set->lattice().primitives().size(), smac.primitives().size());
  // A grid given explicitly in the config must agree with the file's.
  try {
    make([&](PluginContext& c) {
      c.config_dir = dir.path();
      c.params.set("lattice_file", std::string("smac.json"));
      c.params.set("lattice_resolution_m", 0.5, {"config.yaml", 7, 3});
    });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("config.yaml:7:3: lattice_resolution_m 0.5 m disagrees"),
              std::string::npos)
        << e.what();
  }
  // Arcs tighter than this set's radius are refused, naming the file.
  try {
    make([&](PluginContext& c) {
      c.config_dir = dir.path();
      c.params.set("lattice_file", std::string("smac.json"));
      c.params.set("turning_radius_m", 1.5);
    });
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("smac.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tighter than the minimum turning radius 1.5"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tp
