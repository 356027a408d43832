#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "test_support.hpp"
#include "tp/interface_version.hpp"
#include "tp/plugins/plugin_registry.hpp"

namespace tp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string problemsOf(const PluginRegistry& r) {
  std::string s;
  for (const auto& p : r.problems()) s += p.str() + "\n";
  return s;
}

TEST(PluginRegistry, LoadsTheRealPluginsOfTheBuild) {
  PluginRegistry r;
  r.addDirectory(test::pluginDir());
  EXPECT_EQ(problemsOf(r), "");
  const PluginDescriptor* slope = r.find(PluginKind::cost_term, "slope");
  ASSERT_NE(slope, nullptr);
  EXPECT_EQ(slope->interface_version, kInterfaceVersion);
  EXPECT_EQ(slope->kind(), PluginKind::cost_term);
  ASSERT_NE(slope->params.find("tau_slope"), nullptr);
  EXPECT_EQ(slope->params.find("tau_slope")->unit, "1");
  EXPECT_EQ(r.fileOf(*slope).filename(), "tp_slope.so");
  auto term = r.create<CostTerm>("slope");
  ASSERT_NE(term, nullptr);
  EXPECT_EQ(term->reach(), 1);
}

TEST(PluginRegistry, ALibraryWithoutTheFactoryIsAProblemNotACrash) {
  PluginRegistry r;
  r.addDirectory(test::fixturePluginDir("no_factory"));
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_THAT(r.problems()[0].str(),
              HasSubstr("tp_fixture_no_factory.so: not a TerrainPlanner plugin"));
  EXPECT_TRUE(r.plugins().empty());
}

TEST(PluginRegistry, AnotherInterfaceVersionIsRefused) {
  PluginRegistry r;
  r.addDirectory(test::fixturePluginDir("bad_version"));
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_THAT(r.problems()[0].str(),
              HasSubstr("built against plugin interface version 999, this host speaks version " +
                        std::to_string(kInterfaceVersion)));
  EXPECT_EQ(r.find(PluginKind::cost_term, "fixture_bad_version"), nullptr);
}

TEST(PluginRegistry, ADescriptorThatThrowsIsAProblem) {
  PluginRegistry r;
  r.addDirectory(test::fixturePluginDir("throwing_descriptor"));
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_THAT(r.problems()[0].str(), HasSubstr("fixture schema is broken"));
}

TEST(PluginRegistry, AFactoryThatThrowsGivesAPluginErrorNamingTheFile) {
  PluginRegistry r;
  r.addDirectory(test::fixturePluginDir("throwing_factory"));
  EXPECT_TRUE(r.problems().empty());
  try {
    r.create<CostTerm>("fixture_throwing_factory");
    FAIL() << "expected PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tp_fixture_throwing_factory.so: cost_term "
                                    "'fixture_throwing_factory' failed to construct: fixture "
                                    "constructor refuses to run"));
  }
  // The host survives and the registry still works.
  EXPECT_NE(r.find(PluginKind::cost_term, "fixture_throwing_factory"), nullptr);
}

TEST(PluginRegistry, UnknownTypeListsTheKnownTypesOfThatKind) {
  PluginRegistry r;
  r.addDirectory(test::pluginDir());
  try {
    r.create<CostTerm>("slop");
    FAIL() << "expected PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown cost_term type 'slop' (known cost_term types: "));
    EXPECT_THAT(e.what(), HasSubstr("did you mean 'slope'?"));
  }
  // A type of another kind is not found as this kind.
  EXPECT_THROW(r.create<GlobalPlanner>("slope"), PluginError);
}

TEST(PluginRegistry, AWorldWritableDirectoryIsRefused) {
  test::TempDir tmp;
  const fs::path dir = tmp / "plugins";
  fs::create_directories(dir);
  fs::copy_file(fs::path(test::pluginDir()) / "tp_slope.so", dir / "tp_slope.so");
  ::chmod(dir.c_str(), 0777);
  PluginRegistry r;
  r.addDirectory(dir);
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_THAT(r.problems()[0].str(), HasSubstr("world-writable; refusing"));
  EXPECT_TRUE(r.plugins().empty());
}

TEST(PluginRegistry, AWorldWritableLibraryIsRefused) {
  test::TempDir tmp;
  const fs::path dir = tmp / "plugins";
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0755);
  fs::copy_file(fs::path(test::pluginDir()) / "tp_slope.so", dir / "tp_slope.so");
  ::chmod((dir / "tp_slope.so").c_str(), 0666);
  PluginRegistry r;
  r.addDirectory(dir);
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_THAT(r.problems()[0].str(), HasSubstr("tp_slope.so: plugin library is world-writable"));
}

TEST(PluginRegistry, AMissingDirectoryIsAProblem) {
  PluginRegistry r;
  r.addDirectory("/nonexistent/tp-plugins");
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_THAT(r.problems()[0].str(), HasSubstr("does not exist"));
}

TEST(PluginRegistry, TheFirstDirectoryWinsAndTheShadowIsReported) {
  test::TempDir tmp;
  const fs::path dir = tmp / "more";
  fs::create_directories(dir);
  ::chmod(dir.c_str(), 0755);
  fs::copy_file(fs::path(test::pluginDir()) / "tp_slope.so", dir / "tp_slope_copy.so");
  PluginRegistry r;
  r.addDirectory(test::pluginDir());
  r.addDirectory(dir);
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_THAT(r.problems()[0].str(), HasSubstr("cost_term 'slope' is already provided by"));
  EXPECT_EQ(r.fileOf(*r.find(PluginKind::cost_term, "slope")).parent_path(),
            fs::weakly_canonical(test::pluginDir()));
}

TEST(PluginRegistry, ObjectsKeepTheirLibraryLoadedAfterTheRegistryIsGone) {
  std::shared_ptr<CostTerm> term;
  {
    PluginRegistry r;
    r.addDirectory(test::pluginDir());
    term = r.create<CostTerm>("slope");
  }
  // Calls into the plugin's code: would crash if its library had been unloaded.
  const CostTermLayers layers = term->layers();
  ASSERT_FALSE(layers.writes.empty());
  EXPECT_EQ(layers.writes[0], "c_slope");
  term.reset();
}

TEST(PluginRegistry, TpPluginPathIsSearchedAfterTheBuildDirectory) {
  ::setenv("TP_PLUGIN_PATH", (test::fixturePluginDir("layers") + ":/nonexistent").c_str(), 1);
  const auto dirs = PluginRegistry::defaultDirectories();
  ::unsetenv("TP_PLUGIN_PATH");
  ASSERT_EQ(dirs.size(), 3u);
  EXPECT_EQ(dirs[0].filename(), "plugins");
  EXPECT_EQ(dirs[1], test::fixturePluginDir("layers"));
  EXPECT_EQ(dirs[2], "/nonexistent");
}

}  // namespace
}  // namespace tp
