#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "config_test_support.hpp"
#include "tp/pipeline/pipeline_assembly.hpp"

namespace tp {
namespace {

using ::testing::HasSubstr;

TEST(PipelineAssembly, AConfigureThatThrowsNamesTheConfigSection) {
  test::TempDir dir;
  dir.write("vehicles/test.yaml", test::kTestVehicle);
  const auto file =
      dir.write("config.yaml", "plugin_dirs: [" + test::fixturePluginDir("throwing_configure") +
                                   "]\nvehicle: {include: vehicles/test.yaml}\n" + test::kSmallMap +
                                   "cost_terms:\n  - type: fixture_throwing_configure\n");
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  const PipelineConfig config = loadPipelineConfig(file, registry);
  try {
    assemblePipeline(config, registry);
    FAIL() << "expected PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("config.yaml:9:5: cost_term 'fixture_throwing_configure' "
                                    "(fixture_throwing_configure) configure failed: fixture "
                                    "configure rejects everything"));
  }
}

// A soil table named relative to an included scenario file is found beside that file, not
// beside the config that includes it (docs/configuration.md).
TEST(PipelineAssembly, RelativeFileParametersResolveAgainstTheFileThatDeclaresThem) {
  test::TempDir dir;
  std::ifstream table(test::sourceDir() + "/configs/soils/paper.yaml");
  dir.write("base/soils/table.yaml", std::string(std::istreambuf_iterator<char>(table), {}));
  dir.write("base/vehicles/test.yaml", test::kTestVehicle);
  dir.write("base/scenario.yaml",
            "vehicle: {include: vehicles/test.yaml}\n" + std::string(test::kSmallMap) +
                "cost_terms: [{type: soil_bekker, table: soils/table.yaml}]\n");
  const auto file = dir.write("runs/top.yaml", "include: ../base/scenario.yaml\nseed: 4\n");
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  const AssembledPipeline p = assemblePipeline(loadPipelineConfig(file, registry), registry);
  EXPECT_TRUE(p.map->hasFloatLayer("c_soil"));
}

TEST(PipelineAssembly, BuildsTheMapAndRunsTheCostTerms) {
  test::TempDir dir;
  PipelineConfig config;
  ASSERT_EQ(test::configErrors(dir,
                               "vehicle: {include: vehicles/test.yaml}\n" +
                                   std::string(test::kSmallMap) + "cost_terms: [{type: slope}]\n",
                               &config),
            "");
  PluginRegistry registry;
  registry.addDirectory(test::pluginDir());
  AssembledPipeline p = assemblePipeline(config, registry);
  EXPECT_EQ(p.map->geometry().nx(), 32);
  p.cost_model->updateAll(*p.map);
  const auto& c = p.map->floatLayer("c_slope");
  for (float v : c.data()) {
    ASSERT_FALSE(std::isnan(v));
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0f);
  }
}

TEST(PipelineAssembly, RelativePluginDirsResolveAgainstTheConfigFile) {
  test::TempDir dir;
  const std::string err = test::configErrors(
      dir, "plugin_dirs: [no/such/dir]\nvehicle: {include: vehicles/test.yaml}\n" +
               std::string(test::kSmallMap));
  EXPECT_THAT(err, HasSubstr("config.yaml:1:14: plugin_dirs: " + (dir / "no/such/dir").string() +
                             ": plugin directory does not exist"));
}

}  // namespace
}  // namespace tp
