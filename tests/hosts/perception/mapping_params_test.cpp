#include <gtest/gtest.h>

#include <cmath>

#include "mapping_params.hpp"
#include "tp/diagnostics.hpp"

namespace tp::perception {
namespace {

// The message of the InputError that fromParams throws for `values`, or "" if none.
std::string errorOf(const ParamValues& values) {
  try {
    MappingParams::fromParams(values);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

ParamValues defaultsWith(const std::string& name, ParamValue value) {
  ParamValues v = ParamValues::defaultsOf(MappingParams::schema());
  v.set(name, std::move(value));
  return v;
}

TEST(MappingParams, DefaultsRoundTripThroughTheSchema) {
  const MappingParams d;
  const MappingParams p =
      MappingParams::fromParams(ParamValues::defaultsOf(MappingParams::schema()));
  EXPECT_EQ(p.toParams().all(), d.toParams().all());
  EXPECT_DOUBLE_EQ(p.voxel_leaf_m, 0.1);
  EXPECT_DOUBLE_EQ(p.octree_resolution_m, 0.2);
  EXPECT_DOUBLE_EQ(p.max_range_m, 30.0);
  EXPECT_DOUBLE_EQ(p.elevation_update_threshold_m, 0.02);
  // Every key of the schema is a field and the other way round.
  EXPECT_EQ(MappingParams::schema().names().size(), d.toParams().all().size());
  for (const ParamSpec& s : MappingParams::schema().specs()) {
    EXPECT_TRUE(d.toParams().has(s.name)) << s.name;
    EXPECT_FALSE(s.doc.empty()) << s.name;
    EXPECT_FALSE(s.unit.empty()) << s.name;
  }
}

TEST(MappingParams, ReadsGivenValues) {
  ParamValues v = defaultsWith("octree_resolution_m", 0.1);
  v.set("prune_every_n_scans", std::int64_t(3));
  const MappingParams p = MappingParams::fromParams(v);
  EXPECT_DOUBLE_EQ(p.octree_resolution_m, 0.1);
  EXPECT_EQ(p.prune_every_n_scans, 3);
}

TEST(MappingParams, OutOfRangeNamesTheParameterAndTheRange) {
  const std::string e = errorOf(defaultsWith("voxel_leaf_m", -1.0));
  EXPECT_NE(e.find("mapping.voxel_leaf_m"), std::string::npos) << e;
  EXPECT_NE(e.find("[0.01, 2] m"), std::string::npos) << e;
  EXPECT_NE(
      errorOf(defaultsWith("prune_every_n_scans", std::int64_t(0))).find("prune_every_n_scans"),
      std::string::npos);
  EXPECT_NE(errorOf(defaultsWith("octree_every_n_scans", std::int64_t(1) << 40))
                .find("octree_every_n_scans"),
            std::string::npos);
}

TEST(MappingParams, CrossFieldRulesNameTheParameter) {
  EXPECT_NE(errorOf(defaultsWith("clearing_range_m", 40.0)).find("mapping.clearing_range_m"),
            std::string::npos);
  ParamValues v = defaultsWith("max_range_m", 5.0);
  v.set("clearing_range_m", 5.0);
  v.set("min_range_m", 6.0);
  EXPECT_NE(errorOf(v).find("mapping.max_range_m"), std::string::npos);
  EXPECT_NE(errorOf(defaultsWith("prob_hit", 0.99)).find("mapping.prob_hit"), std::string::npos);
  EXPECT_NE(errorOf(defaultsWith("prob_miss", 0.1)).find("mapping.prob_miss"), std::string::npos);
  EXPECT_NE(errorOf(defaultsWith("clear_max_probability", 0.05)).find("clear_max_probability"),
            std::string::npos);
  EXPECT_NE(errorOf(defaultsWith("clear_max_probability", 0.6)).find("clear_max_probability"),
            std::string::npos);
  EXPECT_NE(errorOf(defaultsWith("obstacle_max_height_m", 0.3)).find("obstacle_max_height_m"),
            std::string::npos);
}

TEST(MappingParams, ErrorsPointAtWhereTheValueWasWritten) {
  ParamValues v = ParamValues::defaultsOf(MappingParams::schema());
  v.set("clearing_range_m", 40.0, SourceMark{"configs/run.yaml", 12, 5});
  std::string e = errorOf(v);
  EXPECT_EQ(e.rfind("configs/run.yaml:12:5: mapping.clearing_range_m = 40: ", 0), 0u) << e;
  EXPECT_NE(e.find("mapping.max_range_m (30 m)"), std::string::npos) << e;
  // The rule names the parameter a user would change, and points at that one.
  v = ParamValues::defaultsOf(MappingParams::schema());
  v.set("obstacle_min_height_m", 1.4, SourceMark{"a.yaml", 3, 7});
  v.set("obstacle_max_height_m", 1.5, SourceMark{"a.yaml", 4, 7});
  e = errorOf(v);
  EXPECT_EQ(e.rfind("a.yaml:4:7: mapping.obstacle_max_height_m = 1.5: ", 0), 0u) << e;
  // A range error too.
  v = ParamValues::defaultsOf(MappingParams::schema());
  v.set("voxel_leaf_m", -1.0, SourceMark{"b.yaml", 9, 3});
  EXPECT_EQ(errorOf(v).rfind("b.yaml:9:3: mapping.voxel_leaf_m", 0), 0u) << errorOf(v);
  // A default (no file) gets no prefix.
  EXPECT_EQ(errorOf(defaultsWith("clearing_range_m", 40.0)).rfind("mapping.clearing_range_m", 0),
            0u);
}

TEST(MappingParams, ValidateChecksAStructBuiltInCode) {
  MappingParams p;
  p.mahalanobis_gate = 0.0;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mapping.mahalanobis_gate"), std::string::npos);
  }
  p = {};
  p.voxel_leaf_m = std::nan("");
  EXPECT_THROW(p.validate(), InputError);
}

}  // namespace
}  // namespace tp::perception
