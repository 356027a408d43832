#include "tp/io/map_source.hpp"

#include "tp/diagnostics.hpp"
#include "tp/io/geotiff_io.hpp"
#include "tp/io/label_raster_io.hpp"
#include "tp/io/native_map_io.hpp"
#include "tp/io/occupancy_map_io.hpp"
#include "tp/io/raster_resample.hpp"
#include "tp/io/synthetic_terrain.hpp"
#include "tp/params/exact_integer.hpp"

namespace tp {
namespace fs = std::filesystem;

namespace {

fs::path resolve(const fs::path& base_dir, const std::string& name) {
  const fs::path p(name);
  return p.is_absolute() || base_dir.empty() ? p : base_dir / p;
}

// ---- synthetic ----

ParamSpec sizeRangeParam(std::string name, const SizeRange& def, std::string doc) {
  return numberListParam(std::move(name), std::vector<double>{def.min, def.max}, "m", 2, 0.001,
                         100.0, std::move(doc) + "; 0 < min <= max");
}

ParamSchema syntheticSchema() {
  const SyntheticTerrainParams d;
  return {
      integerParam("cells_x", d.cells_x, 1, 32768, "map width in cells (east)"),
      integerParam("cells_y", d.cells_y, 1, 32768, "map height in cells (north)"),
      numberParam("resolution_m", d.resolution_m, "m", 1e-3, 1e3, "cell size"),
      numberListParam("origin", std::vector<double>{0.0, 0.0}, "m", 2, std::nullopt, std::nullopt,
                      "world (x, y) of the lower-left corner"),
      integerParam("seed", -1, -1, kMaxExactInteger, "random seed; -1 uses the run's seed"),
      integerParam("octaves", d.octaves, 1, 16, "Perlin octaves summed for the elevation"),
      numberParam("persistence", d.persistence, "1", 0.01, 1.0,
                  "amplitude ratio of successive octaves"),
      numberParam("wavelength_m", d.wavelength_m, "m", 0.01, 1e5,
                  "size of the largest terrain features"),
      numberParam("amplitude_m", d.amplitude_m, "m", 0.0, 1e4,
                  "elevation scale: elevation = amplitude_m * Perlin value (about +-1)"),
      stringListParam("soil_labels", d.soil_labels,
                      "soil classes, from the lowest soil-field values up"),
      numberListParam("soil_fractions", d.soil_fractions, "1", std::nullopt, 0.0, 1.0,
                      "share of the map per soil label; must sum to 1"),
      numberParam("soil_wavelength_m", d.soil_wavelength_m, "m", 0.01, 1e5,
                  "size of the soil patches"),
      numberParam("soil_correlation", d.soil_correlation, "1", -1.0, 1.0,
                  "mixes elevation into the soil field: 0 independent, 1 follows elevation"),
      numberParam("obstacle_density", d.obstacle_density, "1", 0.0, 0.5,
                  "fraction of cells covered by obstacles"),
      numberListParam("obstacle_radius_m",
                      std::vector<double>{d.obstacle_radius_min_m, d.obstacle_radius_max_m}, "m", 2,
                      0.001, 100.0,
                      "[min, max] radius of the round obstacles (obstacle_mix empty only)"),
      numberListParam("obstacle_mix", std::vector<double>{}, "1", std::nullopt, 0.0, 1.0,
                      "shares of the obstacle cells [post, boulder, fence, depression], sum 1; "
                      "empty: round obstacles of obstacle_radius_m and no obstacle_height layer"),
      sizeRangeParam("post_radius_m", d.post_radius_m, "[min, max] radius of a post (cylinder)"),
      sizeRangeParam("post_height_m", d.post_height_m, "[min, max] height of a post"),
      sizeRangeParam("boulder_radius_m", d.boulder_radius_m, "[min, max] radius of a boulder"),
      sizeRangeParam("boulder_height_m", d.boulder_height_m,
                     "[min, max] peak height of a boulder (a dome)"),
      sizeRangeParam("fence_length_m", d.fence_length_m,
                     "[min, max] length of a fence (straight, orientation uniform)"),
      numberParam("fence_thickness_m", d.fence_thickness_m, "m", 0.001, 100.0,
                  "thickness of a fence; thinner than a cell still leaves no gaps"),
      numberParam("fence_height_m", d.fence_height_m, "m", 0.001, 100.0, "height of a fence"),
      sizeRangeParam("depression_radius_m", d.depression_radius_m,
                     "[min, max] radius of a depression (a round pit, a negative obstacle)"),
      sizeRangeParam("depression_depth_m", d.depression_depth_m,
                     "[min, max] depth of a depression, carved into the elevation"),
  };
}

SizeRange sizeRange(const ParamValues& v, const std::string& name) {
  const std::vector<double>& r = v.numberList(name);
  if (r.size() != 2) throw InputError(name + " must be [min, max]");
  return {r[0], r[1]};
}

SyntheticTerrainParams syntheticParams(const ParamValues& v, std::uint64_t run_seed) {
  SyntheticTerrainParams p;
  p.cells_x = int(v.integer("cells_x"));
  p.cells_y = int(v.integer("cells_y"));
  p.resolution_m = v.number("resolution_m");
  const std::vector<double>& origin = v.numberList("origin");
  if (origin.size() != 2) throw InputError("origin must be [x, y]");
  p.origin = {origin[0], origin[1]};
  const std::int64_t seed = v.integer("seed");
  p.seed = seed == -1 ? run_seed : std::uint64_t(seed);
  p.octaves = int(v.integer("octaves"));
  p.persistence = v.number("persistence");
  p.wavelength_m = v.number("wavelength_m");
  p.amplitude_m = v.number("amplitude_m");
  p.soil_labels = v.stringList("soil_labels");
  p.soil_fractions = v.numberList("soil_fractions");
  p.soil_wavelength_m = v.number("soil_wavelength_m");
  p.soil_correlation = v.number("soil_correlation");
  p.obstacle_density = v.number("obstacle_density");
  const std::vector<double>& radius = v.numberList("obstacle_radius_m");
  if (radius.size() != 2) throw InputError("obstacle_radius_m must be [min, max]");
  p.obstacle_radius_min_m = radius[0];
  p.obstacle_radius_max_m = radius[1];
  p.obstacle_mix = v.numberList("obstacle_mix");
  p.post_radius_m = sizeRange(v, "post_radius_m");
  p.post_height_m = sizeRange(v, "post_height_m");
  p.boulder_radius_m = sizeRange(v, "boulder_radius_m");
  p.boulder_height_m = sizeRange(v, "boulder_height_m");
  p.fence_length_m = sizeRange(v, "fence_length_m");
  p.fence_thickness_m = v.number("fence_thickness_m");
  p.fence_height_m = v.number("fence_height_m");
  p.depression_radius_m = sizeRange(v, "depression_radius_m");
  p.depression_depth_m = sizeRange(v, "depression_depth_m");
  return p;
}

TerrainMap buildSynthetic(const ParamValues& v, const fs::path&, std::uint64_t run_seed) {
  return generateSyntheticTerrain(syntheticParams(v, run_seed));
}

void checkSynthetic(const ParamValues& v) { validateSyntheticTerrainParams(syntheticParams(v, 1)); }

// ---- files ----

ParamSchema filesSchema() {
  return {
      stringParam("elevation", std::nullopt, "DEM raster: GeoTIFF, ESRI ASCII grid (.asc), ..."),
      numberParam("z_scale", 1.0, "1", 1e-9, 1e9,
                  "multiplies the DEM values (0.01 for a DEM in centimetres)"),
      numberParam("resolution_m", 0.0, "m", 0.0, 1e4,
                  "resample the DEM to this cell size; 0 keeps the file's own"),
      stringParam("resampling", std::string("bilinear"), "how the DEM is resampled",
                  resamplingNames()),
      stringParam("soil_labels", std::string(""),
                  "soil-label raster (GeoTIFF, PNG, ...); needs soil_legend"),
      stringParam("soil_legend", std::string(""), "YAML legend of the soil-label raster"),
      stringParam("occupancy", std::string(""),
                  "ROS map_server YAML; resampled (nearest) onto the DEM's grid"),
  };
}

TerrainMap buildFiles(const ParamValues& v, const fs::path& base, std::uint64_t) {
  DemReadOptions dem;
  dem.z_scale = v.number("z_scale");
  dem.resolution = v.number("resolution_m");
  dem.resampling = parseResampling(v.string("resampling"));
  TerrainMap map = readDemRaster(resolve(base, v.string("elevation")), dem);

  const std::string& labels = v.string("soil_labels");
  const std::string& legend = v.string("soil_legend");
  if (labels.empty() != legend.empty())
    throw InputError("soil_labels and soil_legend go together: give both or neither");
  if (!labels.empty()) {
    const LabelLegend l = readLabelLegend(resolve(base, legend));
    map.addLabelLayer(layers::kSoilLabel) =
        readLabelRaster(resolve(base, labels), l, map.geometry(), map.crsWkt());
  }

  if (const std::string& occ = v.string("occupancy"); !occ.empty()) {
    const TerrainMap grid = readOccupancyMap(resolve(base, occ));
    map.addFloatLayer(layers::kOccupancy) = resampleLayer(
        grid.floatLayer(layers::kOccupancy), grid.geometry(), map.geometry(), Resampling::nearest);
  }
  return map;
}

// ---- native ----

ParamSchema nativeSchema() {
  return {stringParam("file", std::nullopt, "native map cache written by writeNativeMap")};
}

TerrainMap buildNative(const ParamValues& v, const fs::path& base, std::uint64_t) {
  return readNativeMap(resolve(base, v.string("file")));
}

// A spec assembled in code may leave out defaults; fill them in and refuse strangers, so
// that the builders can read every declared key.
ParamValues completed(const ParamValues& given, const ParamSchema& schema) {
  ParamValues out = ParamValues::defaultsOf(schema);
  for (const auto& [name, value] : given.all()) {
    if (!schema.find(name))
      throw InputError("unknown parameter '" + name + "' (known: " + joinedNames(schema.names()) +
                       ")");
    out.set(name, value, given.where(name));
  }
  for (const ParamSpec& spec : schema.specs())
    if (!out.has(spec.name))
      throw InputError("missing required parameter '" + spec.name + "' (" + spec.doc + ")");
  return out;
}

}  // namespace

const std::vector<MapSourceType>& mapSourceTypes() {
  static const std::vector<MapSourceType> types{
      {"synthetic", "procedural world: Perlin elevation, soil patches, obstacles",
       syntheticSchema(), buildSynthetic, checkSynthetic},
      {"files",
       "DEM raster with optional soil-label raster and map_server occupancy map",
       filesSchema(),
       buildFiles,
       {}},
      {"native",
       "native binary map cache (every layer, fast to load)",
       nativeSchema(),
       buildNative,
       {}},
  };
  return types;
}

const MapSourceType* findMapSourceType(const std::string& type) {
  for (const MapSourceType& t : mapSourceTypes())
    if (t.type == type) return &t;
  return nullptr;
}

std::vector<std::string> mapSourceTypeNames() {
  std::vector<std::string> names;
  for (const MapSourceType& t : mapSourceTypes()) names.push_back(t.type);
  return names;
}

TerrainMap buildMap(const MapSourceSpec& spec, std::uint64_t run_seed) {
  const std::string where = spec.where.str();
  const std::string prefix = (where.empty() ? "" : where + ": ") + "map";
  const MapSourceType* type = findMapSourceType(spec.type);
  if (!type)
    throw InputError(prefix + ": unknown type '" + spec.type +
                     "' (known: " + joinedNames(mapSourceTypeNames()) + ")");
  try {
    return type->build(completed(spec.params, type->schema), spec.base_dir, run_seed);
  } catch (const InputError& e) {
    throw InputError(prefix + " (" + spec.type + "): " + e.what());
  }
}

}  // namespace tp
