#include "tp/io/occupancy_map_io.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "gdal_support.hpp"
#include "tp/config/yaml_source.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/atomic_file.hpp"
#include "yaml_fields.hpp"

namespace tp {
namespace fs = std::filesystem;

namespace {

constexpr const char* kWhat = "occupancy map";
// map_saver's convention: this grey reads as unknown under the default thresholds.
constexpr unsigned char kUnknownGrey = 205;
constexpr double kWriteOccupied = 0.65;
constexpr double kWriteFree = 0.196;

std::optional<double> threshold(const YamlEntry& e, Diagnostics& diags) {
  std::optional<double> v = yaml_fields::number(e, diags);
  if (v && (*v < 0.0 || *v > 1.0)) {
    diags.error(e.value.mark(), "'" + e.key + "' must be in [0, 1]");
    return std::nullopt;
  }
  return v;
}

// map_server writes 0/1; YAML booleans mean the same.
std::optional<bool> negateFlag(const YamlEntry& e, Diagnostics& diags) {
  const YAML::Node& n = e.value.node;
  if (n.IsScalar()) {
    try {
      const int v = n.as<int>();
      if (v == 0 || v == 1) return v == 1;
    } catch (const YAML::Exception&) {
      try {
        return n.as<bool>();
      } catch (const YAML::Exception&) {
      }
    }
  }
  diags.error(e.value.mark(), "'negate' must be 0 or 1");
  return std::nullopt;
}

std::optional<OccupancyMode> modeOf(const YamlEntry& e, Diagnostics& diags) {
  const std::optional<std::string> s = yaml_fields::string(e, diags);
  if (!s) return std::nullopt;
  if (*s == "trinary") return OccupancyMode::trinary;
  if (*s == "scale") return OccupancyMode::scale;
  if (*s == "raw") return OccupancyMode::raw;
  diags.error(e.value.mark(), "unknown mode '" + *s + "' (known: trinary, scale, raw)");
  return std::nullopt;
}

void readOrigin(const YamlEntry& e, OccupancyMapInfo& info, Diagnostics& diags) {
  const std::optional<std::vector<double>> o = yaml_fields::numberList(e, 3, diags);
  if (!o) return;
  if ((*o)[2] != 0.0)
    diags.error(e.value.mark(), "origin yaw is " + std::to_string((*o)[2]) +
                                    " rad: rotated maps are not supported (yaw must be 0)");
  info.origin = {(*o)[0], (*o)[1]};
}

// One pixel's occupancy under the map_server rules; `grey` is the colour average.
float occupancyOf(double grey, bool transparent, const OccupancyMapInfo& m) {
  if (m.negate) grey = 255.0 - grey;
  if (m.mode == OccupancyMode::raw) return grey <= 100.0 ? float(grey / 100.0) : kUnknown;
  const double p = (255.0 - grey) / 255.0;
  if (m.mode == OccupancyMode::scale && transparent) return kUnknown;
  if (p > m.occupied_thresh) return 1.0f;
  if (p < m.free_thresh) return 0.0f;
  if (m.mode == OccupancyMode::scale)
    return float((p - m.free_thresh) / (m.occupied_thresh - m.free_thresh));
  return kUnknown;
}

// The colour average of every pixel and whether it is fully transparent (GDAL row order).
void readPixels(GDALDataset& ds, const fs::path& image, std::vector<double>& grey,
                std::vector<bool>& transparent) {
  const int bands = ds.GetRasterCount();
  if (bands > 4)
    throw InputError(image.string() + ": has " + std::to_string(bands) +
                     " bands; expected grey, grey+alpha, RGB or RGBA");
  for (int b = 1; b <= bands; ++b)
    if (ds.GetRasterBand(b)->GetRasterDataType() != GDT_Byte)
      throw InputError(image.string() + ": pixels must be 8-bit");
  const bool has_alpha = bands == 2 || bands == 4;
  const int colours = has_alpha ? bands - 1 : bands;
  grey.assign(std::size_t(ds.GetRasterXSize()) * ds.GetRasterYSize(), 0.0);
  for (int b = 1; b <= colours; ++b) {
    const std::vector<double> band = gdal::readBand(*ds.GetRasterBand(b), image);
    for (std::size_t i = 0; i < grey.size(); ++i) grey[i] += band[i] / colours;
  }
  transparent.assign(grey.size(), false);
  if (has_alpha) {
    const std::vector<double> alpha = gdal::readBand(*ds.GetRasterBand(bands), image);
    for (std::size_t i = 0; i < grey.size(); ++i) transparent[i] = alpha[i] == 0.0;
  }
}

std::string number(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest exact round trip
  return std::string(buf, end);
}

unsigned char greyOf(float v) {
  if (std::isnan(v)) return kUnknownGrey;
  const double clamped = std::clamp(double(v), 0.0, 1.0);
  return static_cast<unsigned char>(std::lround(255.0 * (1.0 - clamped)));
}

}  // namespace

OccupancyMapInfo readOccupancyMapInfo(const fs::path& yaml_file) {
  Diagnostics diags;
  OccupancyMapInfo info;
  info.yaml_file = yaml_file;
  const YamlNode root = loadYamlFile(yaml_file, diags);
  diags.throwIfAny();
  if (!root.node.IsMap()) {
    diags.error(root.mark(), "an occupancy map YAML must be a mapping (image, resolution, ...)");
    diags.throwIfAny();
  }
  const std::vector<YamlEntry> entries = mappingEntries(root, kWhat, diags);
  yaml_fields::reportUnknownKeys(
      entries,
      {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"}, kWhat,
      diags);
  const SourceMark top = root.mark();
  auto find = [&](const char* key, bool required) {
    return yaml_fields::find(entries, key, required, top, kWhat, diags);
  };
  if (const YamlEntry* e = find("image", true))
    if (auto s = yaml_fields::string(*e, diags)) {
      if (s->empty()) diags.error(e->value.mark(), "'image' is empty");
      const fs::path p(*s);
      info.image = p.is_absolute() ? p : root.dir() / p;
    }
  if (const YamlEntry* e = find("resolution", true))
    if (auto r = yaml_fields::number(*e, diags)) {
      if (*r <= 0.0) diags.error(e->value.mark(), "'resolution' must be > 0 m");
      info.resolution = *r;
    }
  if (const YamlEntry* e = find("origin", true)) readOrigin(*e, info, diags);
  if (const YamlEntry* e = find("negate", false))
    if (auto v = negateFlag(*e, diags)) info.negate = *v;
  if (const YamlEntry* e = find("occupied_thresh", false))
    if (auto v = threshold(*e, diags)) info.occupied_thresh = *v;
  const YamlEntry* free_entry = find("free_thresh", false);
  if (free_entry)
    if (auto v = threshold(*free_entry, diags)) info.free_thresh = *v;
  if (info.free_thresh > info.occupied_thresh)
    diags.error(free_entry ? free_entry->value.mark() : top,
                "free_thresh (" + number(info.free_thresh) + ") exceeds occupied_thresh (" +
                    number(info.occupied_thresh) + ")");
  if (const YamlEntry* e = find("mode", false))
    if (auto m = modeOf(*e, diags)) info.mode = *m;
  diags.throwIfAny();
  return info;
}

TerrainMap readOccupancyMap(const fs::path& yaml_file, const std::string& layer_name) {
  const OccupancyMapInfo info = readOccupancyMapInfo(yaml_file);
  gdal::QuietErrors quiet;
  gdal::DatasetPtr ds = gdal::openRaster(info.image);
  std::vector<double> grey;
  std::vector<bool> transparent;
  readPixels(*ds, info.image, grey, transparent);

  const int w = ds->GetRasterXSize(), h = ds->GetRasterYSize();
  TerrainMap map(GridGeometry(info.origin, info.resolution, w, h));
  FloatLayer& layer = map.addFloatLayer(layer_name);
  for (int row = 0; row < h; ++row) {  // image row 0 is the top (north): our iy = h - 1
    float* out = layer.row(h - 1 - row);
    for (int col = 0; col < w; ++col) {
      const std::size_t i = std::size_t(row) * w + col;
      out[col] = occupancyOf(grey[i], transparent[i], info);
    }
  }
  return map;
}

void writeOccupancyMap(const TerrainMap& map, const std::string& layer_name,
                       const fs::path& yaml_file, const std::string& image_name) {
  const FloatLayer& layer = map.floatLayer(layer_name);
  const GridGeometry& g = map.geometry();
  const std::string image = image_name.empty() ? yaml_file.stem().string() + ".pgm" : image_name;

  std::string pgm = "P5\n" + std::to_string(g.nx()) + " " + std::to_string(g.ny()) + "\n255\n";
  const std::size_t header = pgm.size();
  pgm.resize(header + g.cellCount());
  for (int row = 0; row < g.ny(); ++row) {
    const float* in = layer.row(g.ny() - 1 - row);
    for (int col = 0; col < g.nx(); ++col)
      pgm[header + std::size_t(row) * g.nx() + col] = char(greyOf(in[col]));
  }
  const std::string yaml = "image: " + image +
                           "\nmode: trinary\nresolution: " + number(g.resolution()) +
                           "\norigin: [" + number(g.origin().x()) + ", " + number(g.origin().y()) +
                           ", 0.0]\nnegate: 0\noccupied_thresh: " + number(kWriteOccupied) +
                           "\nfree_thresh: " + number(kWriteFree) + "\n";
  // The image goes first: a YAML on disk then never names a missing or partial image.
  writeFileAtomically(yaml_file.parent_path() / image, pgm);
  writeFileAtomically(yaml_file, yaml);
}

}  // namespace tp
