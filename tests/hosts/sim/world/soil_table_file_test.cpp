#include "soil_table_file.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"
#include "world_test_util.hpp"

namespace tp::sim {
namespace {

using test::expectInputError;

TEST(SoilTableFile, ReadsThePaperTableInSI) {
  const SoilTable t = readSoilTable(test::paperTable());
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t.at("pavement").nominal.k_c, 1.0e6);
  EXPECT_DOUBLE_EQ(t.at("pavement").nominal.k_phi, 1.0e7);
  EXPECT_DOUBLE_EQ(t.at("sand").nominal.n, 1.2);
  EXPECT_DOUBLE_EQ(t.at("gravel").nominal.k_c, 0.0);
  EXPECT_EQ(t.at("loam").where.line, 8);  // the key's line in the file
}

TEST(SoilTableFile, KiloNewtonTablesAreConverted) {
  const SoilTable t =
      readSoilTable(std::filesystem::path(TP_SOURCE_DIR) / "configs/soils/wong.yaml");
  EXPECT_DOUBLE_EQ(t.at("dry_sand").nominal.k_c, 990.0);
  EXPECT_DOUBLE_EQ(t.at("dry_sand").nominal.k_phi, 1528.43e3);
  EXPECT_DOUBLE_EQ(t.at("dry_sand").nominal.n, 1.1);
}

TEST(SoilTableFile, BadEntriesAreReportedWithFileAndLine) {
  tp::test::TempDir dir;
  const auto file = dir.write("soils.yaml",
                              "force_unit: N\n"
                              "soils:\n"
                              "  mud: {k_c: 1.0e3, k_phi: 1.0e5, n: 2.0}\n"
                              "  clay: {k_c: -1.0, k_phi: 1.0e5, n: 1.0}\n"
                              "  silt: {k_c: 1.0, k_phi: lots, n: 1.0}\n"
                              "  peat: {k_c: 1.0, k_phi: 1.0, n: 1.0, colour: brown}\n");
  const std::string f = file.string();
  expectInputError([&] { readSoilTable(file); },
                   {f + ":3:", "mud.n", "< 2", f + ":4:", "clay", "k_c", f + ":5:", "silt", "k_phi",
                    f + ":6:", "colour"});
  expectInputError([&] { readSoilTable(dir / "missing.yaml"); }, {"missing.yaml", "cannot open"});
  const auto no_soils = dir.write("none.yaml", "force_unit: kN\n");
  expectInputError([&] { readSoilTable(no_soils); }, {"none.yaml", "soils"});
  const auto bad_unit =
      dir.write("unit.yaml", "force_unit: lbf\nsoils: {a: {k_c: 1, k_phi: 1, n: 1}}\n");
  expectInputError([&] { readSoilTable(bad_unit); }, {"unit.yaml:1:", "force_unit"});
}

}  // namespace
}  // namespace tp::sim
