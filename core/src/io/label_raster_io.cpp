#include "tp/io/label_raster_io.hpp"

#include <charconv>
#include <cmath>

#include "gdal_support.hpp"
#include "tp/config/yaml_source.hpp"
#include "tp/diagnostics.hpp"
#include "tp/io/crs.hpp"
#include "yaml_fields.hpp"

namespace tp {
namespace fs = std::filesystem;

namespace {

std::optional<std::int64_t> parseInteger(const std::string& s) {
  std::int64_t v = 0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end) return std::nullopt;
  return v;
}

void readClasses(const YamlEntry& labels, LabelLegend& legend, Diagnostics& diags) {
  if (!labels.value.node.IsMap()) {
    diags.error(labels.value.mark(), "'labels' must be a mapping {raster value: class name}");
    return;
  }
  for (const YamlEntry& e : mappingEntries(labels.value, "labels", diags)) {
    const std::optional<std::int64_t> value = parseInteger(e.key);
    const std::optional<std::string> name = yaml_fields::string(e, diags);
    if (!value) {
      diags.error(e.key_mark, "label value '" + e.key + "' is not an integer");
      continue;
    }
    if (!name) continue;
    if (name->empty()) {
      diags.error(e.value.mark(), "empty class name for label value " + e.key);
      continue;
    }
    if (legend.classes.count(*value)) {
      diags.error(e.key_mark, "label value " + e.key + " is listed twice");
      continue;
    }
    auto it = std::find(legend.names.begin(), legend.names.end(), *name);
    if (it == legend.names.end()) it = legend.names.insert(legend.names.end(), *name);
    legend.classes[*value] = std::int32_t(it - legend.names.begin());
  }
}

// Where the raster's pixels lie: its own georeference, else the legend's, else the target's.
GridGeometry rasterGrid(GDALDataset& ds, const LabelLegend& legend, const GridGeometry& target,
                        const fs::path& file) {
  const int w = ds.GetRasterXSize(), h = ds.GetRasterYSize();
  const std::optional<gdal::GeoTransform> gt = gdal::geoTransformOf(ds);
  if (gt && legend.origin)
    throw InputError(file.string() + ": has its own georeference, but legend " +
                     legend.file.string() + " gives origin/resolution too; remove one");
  if (gt) return gdal::gridOf(*gt, w, h, file);
  if (legend.origin) {
    if (!legend.resolution)
      throw InputError(legend.file.string() + ": 'origin' given without 'resolution'");
    return GridGeometry(*legend.origin, *legend.resolution, w, h);
  }
  if (w == target.nx() && h == target.ny()) return target;
  throw InputError(file.string() + ": has no georeference and its size " + std::to_string(w) +
                   " x " + std::to_string(h) + " differs from the map's " +
                   std::to_string(target.nx()) + " x " + std::to_string(target.ny()) +
                   "; give origin and resolution in the legend " + legend.file.string());
}

// Raster values -> class indices (NaN = unknown), checking every pixel against the legend.
void classify(std::vector<double>& values, int width, const LabelLegend& legend,
              std::optional<double> file_nodata, const fs::path& file) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    double& v = values[i];
    if (std::isnan(v) || (file_nodata && v == *file_nodata) ||
        (legend.nodata && v == double(*legend.nodata))) {
      v = std::nan("");
      continue;
    }
    const auto pixel = [&] {
      return " at pixel (" + std::to_string(i % width) + ", " + std::to_string(i / width) +
             ") (column, row; row 0 = top)";
    };
    if (v != std::floor(v) || std::abs(v) > 9e15)
      throw InputError(file.string() + ": value " + std::to_string(v) + pixel() +
                       " is not an integer label");
    auto it = legend.classes.find(std::int64_t(v));
    if (it == legend.classes.end())
      throw InputError(file.string() + ": value " + std::to_string(std::int64_t(v)) + pixel() +
                       " is not in the legend " + legend.file.string());
    v = it->second;
  }
}

}  // namespace

LabelLegend readLabelLegend(const fs::path& file) {
  Diagnostics diags;
  LabelLegend legend;
  legend.file = file;
  const YamlNode root = loadYamlFile(file, diags);
  diags.throwIfAny();
  if (!root.node.IsMap()) {
    diags.error(root.mark(), "a label legend must be a mapping with a 'labels' key");
    diags.throwIfAny();
  }
  const std::vector<YamlEntry> entries = mappingEntries(root, "label legend", diags);
  yaml_fields::reportUnknownKeys(entries, {"labels", "nodata", "origin", "resolution"},
                                 "label legend", diags);
  const SourceMark top = root.mark();
  if (const YamlEntry* e = yaml_fields::find(entries, "labels", true, top, "label legend", diags))
    readClasses(*e, legend, diags);
  if (const YamlEntry* e = yaml_fields::find(entries, "nodata", false, top, "", diags))
    legend.nodata = yaml_fields::integer(*e, diags);
  if (const YamlEntry* e = yaml_fields::find(entries, "origin", false, top, "", diags))
    if (auto xy = yaml_fields::numberList(*e, 2, diags)) legend.origin = {(*xy)[0], (*xy)[1]};
  const YamlEntry* res = yaml_fields::find(entries, "resolution", false, top, "", diags);
  if (res) {
    legend.resolution = yaml_fields::number(*res, diags);
    if (legend.resolution && *legend.resolution <= 0.0)
      diags.error(res->value.mark(), "'resolution' must be > 0 m");
  }
  if (bool(legend.origin) != bool(res))
    diags.error(top, "'origin' and 'resolution' go together: give both or neither");
  if (legend.names.empty() && diags.empty()) diags.error(top, "'labels' lists no label");
  diags.throwIfAny();
  return legend;
}

LabelLayer readLabelRaster(const fs::path& raster, const LabelLegend& legend,
                           const GridGeometry& target, const std::string& target_crs_wkt) {
  gdal::QuietErrors quiet;
  gdal::DatasetPtr ds = gdal::openRaster(raster);
  if (ds->GetRasterCount() != 1)
    throw InputError(raster.string() + ": has " + std::to_string(ds->GetRasterCount()) +
                     " bands; a label raster has one (save it as grey or paletted)");
  const std::string crs = gdal::crsWktOf(*ds);
  if (!crs.empty() && !target_crs_wkt.empty() && !sameCrs(crs, target_crs_wkt))
    throw InputError(raster.string() + ": its CRS differs from the map's; reproject it first");
  const GridGeometry grid = rasterGrid(*ds, legend, target, raster);

  GDALRasterBand& band = *ds->GetRasterBand(1);
  std::vector<double> classes = gdal::readBand(band, raster);
  classify(classes, grid.nx(), legend, gdal::noDataOf(band), raster);

  if (grid != target) {  // nearest onto the map's grid, by GDAL, from the classified copy
    gdal::DatasetPtr mem = gdal::memoryDataset(grid, 1, GDT_Float64);
    if (mem->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, grid.nx(), grid.ny(), classes.data(),
                                        grid.nx(), grid.ny(), GDT_Float64, 0, 0,
                                        nullptr) != CE_None)
      throw InputError(raster.string() + ": cannot resample: " + gdal::lastError());
    classes = gdal::warpBand(*mem, 1, gdal::geoTransformOf(grid), std::nan(""), target,
                             Resampling::nearest, raster);
  }
  for (double& v : classes)
    if (std::isnan(v)) v = kUnknownLabel;
  LabelLayer out(target.nx(), target.ny());
  out.legend = legend.names;
  gdal::flipRowsInto(classes, target.nx(), target.ny(), out.data().data());
  return out;
}

}  // namespace tp
