#include "run_view_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "derived_layers.hpp"
#include "sim_world.hpp"
#include "test_support.hpp"
#include "tp/diagnostics.hpp"

namespace tp::viewer {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TerrainMap map(int nx, int ny, float slope_x) {
  TerrainMap m(GridGeometry({10.0, -5.0}, 0.1, nx, ny));
  FloatLayer& h = m.addFloatLayer(layers::kElevation);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) h(ix, iy) = slope_x * 0.1f * float(ix) + 0.01f * float(iy);
  LabelLayer& soil = m.addLabelLayer(layers::kSoilLabel);
  soil.legend = {"loam", "sand"};
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) soil(ix, iy) = ix < nx / 2 ? 0 : 1;
  m.addFloatLayer(layers::kOccupancy, 0.0f)(3, 2) = 1.0f;
  return m;
}

json readJson(const fs::path& f) {
  std::ifstream in(f);
  return json::parse(in);
}

std::vector<std::uint8_t> readBytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Written {
  test::TempDir dir;
  json manifest;
  json layer(const std::string& id) const {
    for (const json& l : manifest["layers"])
      if (l["id"] == id) return l;
    return nullptr;
  }
};

void write(Written& w, int max_side = 0) {
  TerrainMap truth = map(20, 10, 0.5f);
  truth.addFloatLayer(layers::kTrueKc, 900.0f);
  truth.addFloatLayer(layers::kTrueKphi, 1.5e5f);
  truth.addFloatLayer(layers::kTrueN, 1.0f);
  truth.addFloatLayer(layers::kSurface, 0.0f);  // the world's internals stay out
  const TerrainMap prior = map(20, 10, 0.0f);
  TerrainMap belief = map(20, 10, 0.5f);
  FloatLayer& cost = belief.addFloatLayer(layers::kCTotal, 0.25f);
  cost(0, 0) = std::numeric_limits<float>::infinity();
  cost(1, 0) = kUnknown;
  belief.addFloatLayer("lethal", 0.0f);
  sim::RunResult r;
  r.tick_ms["total"] = {1.0, 2.0};
  r.plans.push_back({0.0, "seeded", "", {{{10.5, -4.5, 0.0}, 0.0, 0.0, false}}, {}, {}});
  RunViewInputs in;
  in.truth = &truth;
  in.prior = &prior;
  in.belief = &belief;
  in.run = &r;
  in.vehicle.name = "test car";
  in.vehicle.mass_kg = 20;
  in.vehicle.wheel_radius_m = 0.1;
  in.vehicle.tyre_width_m = 0.05;
  in.max_side = max_side;
  writeRunViewData(in, w.dir.path());
  w.manifest = readJson(w.dir / "view/manifest.json");
}

TEST(RunViewData, ManifestNamesTheFormatGridAndEveryLayer) {
  Written w;
  write(w);
  const json& m = w.manifest;
  EXPECT_EQ(m["format"], "terrainplanner-view");
  EXPECT_EQ(m["format_version"], 1);
  EXPECT_EQ(m["grid"]["nx"], 20);
  EXPECT_DOUBLE_EQ(m["grid"]["origin"][0].get<double>(), 10.0);
  EXPECT_EQ(m["stride"], 1);
  std::vector<std::string> ids;
  for (const json& l : m["layers"]) ids.push_back(l["id"]);
  const std::vector<std::string> expected{
      "truth/elevation",  "truth/occupancy",  "truth/soil_label",  "truth/true_sinkage",
      "prior/elevation",  "prior/occupancy",  "prior/soil_label",  "belief/c_total",
      "belief/elevation", "belief/occupancy", "belief/soil_label", "belief/slope"};
  EXPECT_EQ(ids, expected);
  EXPECT_EQ(m["vehicle"]["name"], "test car");
  EXPECT_TRUE(fs::exists(w.dir / "view/paths.json"));
  EXPECT_EQ(readJson(w.dir / "view/ticks.json")["ticks"], 2);
  EXPECT_EQ(readJson(w.dir / "view/paths.json")["plans"].size(), 1u);
}

TEST(RunViewData, LayerFilesDecodeToTheMapsValues) {
  Written w;
  write(w);
  const json cost = w.layer("belief/c_total");
  ASSERT_FALSE(cost.is_null());
  const auto bytes = readBytes(w.dir / "view" / cost["file"].get<std::string>());
  ASSERT_EQ(bytes.size(), 20u * 10u * 2u);
  EXPECT_EQ(cost["bytes"], bytes.size());
  auto code = [&](int ix, int iy) {
    const std::size_t i = 2 * (std::size_t(iy) * 20 + ix);
    return bytes[i] | (bytes[i + 1] << 8);
  };
  EXPECT_EQ(code(0, 0), cost["codes"]["plus_infinity"]);
  EXPECT_EQ(code(1, 0), cost["codes"]["unknown"]);
  EXPECT_NEAR(cost["offset"].get<double>() + cost["scale"].get<double>() * code(5, 5), 0.25, 1e-6);
  EXPECT_EQ(cost["cells"]["plus_infinity"], 1);

  const json elevation = w.layer("truth/elevation");
  const auto h = readBytes(w.dir / "view" / elevation["file"].get<std::string>());
  const std::size_t i = 2 * (7 * 20 + 13);  // cell (13, 7)
  const double value = elevation["offset"].get<double>() +
                       elevation["scale"].get<double>() * (h[i] | (h[i + 1] << 8));
  EXPECT_NEAR(value, 0.5 * 0.1 * 13 + 0.01 * 7,
              (elevation["max"].get<double>() - elevation["min"].get<double>()) / 65532);

  const json soil = w.layer("belief/soil_label");
  EXPECT_EQ(soil["dtype"], "uint8");
  EXPECT_EQ(soil["legend"], json::array({"loam", "sand"}));
  const auto s = readBytes(w.dir / "view" / soil["file"].get<std::string>());
  EXPECT_EQ(s[0], 0);
  EXPECT_EQ(s[19], 1);
}

TEST(RunViewData, LargeMapsAreStoredEveryNthCell) {
  Written w;
  write(w, 8);  // 20 x 10 cells, at most 8 a side: every 3rd cell
  EXPECT_EQ(w.manifest["stride"], 3);
  EXPECT_EQ(w.manifest["stored_grid"]["nx"], 7);
  EXPECT_EQ(w.manifest["stored_grid"]["ny"], 4);
  EXPECT_NEAR(w.manifest["stored_grid"]["resolution"].get<double>(), 0.3, 1e-12);
  const json l = w.layer("truth/elevation");
  EXPECT_EQ(l["shape"], json::array({4, 7}));
  EXPECT_EQ(readBytes(w.dir / "view" / l["file"].get<std::string>()).size(), 7u * 4u * 2u);
}

TEST(RunViewData, NeedsTheTruthAndTheRun) {
  test::TempDir dir;
  EXPECT_THROW(writeRunViewData(RunViewInputs{}, dir.path()), InputError);
}

}  // namespace
}  // namespace tp::viewer
