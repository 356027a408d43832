#include "run_view_data.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "derived_layers.hpp"
#include "layer_encoding.hpp"
#include "layer_info.hpp"
#include "run_view_json.hpp"
#include "sim_world.hpp"
#include "tp/diagnostics.hpp"
#include "view_format.hpp"

namespace tp::viewer {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json gridJson(const GridGeometry& g) {
  return {{"origin", {g.origin().x(), g.origin().y()}},
          {"resolution", g.resolution()},
          {"nx", g.nx()},
          {"ny", g.ny()}};
}

void writeBytes(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) throw InputError(file.string() + ": cannot write the view layer");
}

void writeJson(const fs::path& file, const json& j) {
  std::ofstream out(file);
  out << j.dump() << "\n";
  if (!out) throw InputError(file.string() + ": cannot write");
}

// Writes the layers one by one and collects their manifest entries.
class LayerWriter {
 public:
  LayerWriter(fs::path view_dir, const GridGeometry& grid, int max_side)
      : dir_(std::move(view_dir)),
        stride_(viewStride(grid.nx(), grid.ny(), max_side)),
        grid_(grid) {
    fs::create_directories(dir_ / "layers");
  }

  void addFloat(const std::string& source, const std::string& name, const FloatLayer& layer,
                const hosts::LayerInfo& info) {
    const EncodedLayer e = encodeFloatLayer(layer, stride_);
    json entry = common(source, name, "float", e, info);
    entry["scale"] = e.scale;
    entry["offset"] = e.offset;
    entry["min"] = e.min;
    entry["max"] = e.max;
    entry["codes"] = {{"unknown", kCodeUnknown},
                      {"plus_infinity", kCodePlusInfinity},
                      {"minus_infinity", kCodeMinusInfinity},
                      {"max_finite", kMaxFinite}};
    entry["cells"] = {{"unknown", e.unknown_cells},
                      {"plus_infinity", e.plus_infinite_cells},
                      {"minus_infinity", e.minus_infinite_cells}};
    entries_.push_back(std::move(entry));
  }

  void addLabel(const std::string& source, const std::string& name, const LabelLayer& layer) {
    const EncodedLayer e = encodeLabelLayer(layer, stride_);
    json entry = common(source, name, "label", e, hosts::layerInfo(name));
    entry["legend"] = layer.legend;
    entry["codes"] = {{"unknown", e.dtype == "uint8" ? int(kLabelUnknown8) : int(kCodeUnknown)}};
    entry["cells"] = {{"unknown", e.unknown_cells}};
    entries_.push_back(std::move(entry));
  }

  // Every standard layer the map has, under `source`.
  void addMap(const std::string& source, const TerrainMap& map) {
    for (const std::string& name : map.layerNames()) {
      if (!wanted(name)) continue;
      if (map.geometry() != grid_) {
        throw InputError("viewer: the " + source + " map's geometry differs from the truth's");
      }
      if (map.hasLabelLayer(name))
        addLabel(source, name, map.labelLayer(name));
      else
        addFloat(source, name, map.floatLayer(name), hosts::layerInfo(name));
    }
  }

  int stride() const { return stride_; }
  const json& entries() const { return entries_; }

 private:
  // The map's standard layers and the cost terms' (c_*); not the lethal masks (c_total has
  // them as +inf), nor the world's internals (surface, true Bekker parameters).
  static bool wanted(const std::string& name) {
    return name == layers::kElevation || name == layers::kSoilLabel || name == layers::kOccupancy ||
           name.rfind("c_", 0) == 0;
  }

  json common(const std::string& source, const std::string& name, const char* kind,
              const EncodedLayer& e, const hosts::LayerInfo& info) {
    const std::string file =
        "layers/" + source + "." + name + "." + (e.dtype == "uint8" ? "u8" : "u16");
    writeBytes(dir_ / file, e.bytes);
    return {{"id", source + "/" + name},
            {"source", source},
            {"name", name},
            {"kind", kind},
            {"meaning", info.meaning},
            {"unit", info.unit},
            {"file", file},
            {"dtype", e.dtype},
            {"byte_order", "little"},
            {"shape", {e.ny, e.nx}},
            {"stride", e.stride},
            {"bytes", e.bytes.size()}};
  }

  fs::path dir_;
  int stride_;
  GridGeometry grid_;
  json entries_ = json::array();
};

}  // namespace

void writeRunViewData(const RunViewInputs& in, const fs::path& run_dir) {
  if (!in.truth || !in.run)
    throw InputError("viewer: a run's view data needs the truth and the run");
  const GridGeometry& grid = in.truth->geometry();
  const fs::path dir = run_dir / kViewDir;
  LayerWriter layers(dir, grid, in.max_side > 0 ? in.max_side : kMaxStoredSide);
  layers.addMap("truth", *in.truth);
  if (in.truth->hasFloatLayer(layers::kTrueKc) && in.truth->hasFloatLayer(layers::kTrueKphi) &&
      in.truth->hasFloatLayer(layers::kTrueN))
    layers.addFloat("truth", layers::kTrueSinkage, trueSinkageRatio(*in.truth, in.vehicle),
                    {"true sinkage z/R of the wheels (the judge's)", "1"});
  if (in.prior) layers.addMap("prior", *in.prior);
  if (in.belief) {
    layers.addMap("belief", *in.belief);
    if (in.belief->hasFloatLayer(layers::kElevation))
      layers.addFloat("belief", layers::kSlopeAngle, slopeAngle(*in.belief),
                      {"slope angle atan|∇h| of the mapped elevation", "rad"});
  }
  writeJson(dir / "paths.json", plansJson(*in.run, in.rate_hz));
  writeJson(dir / "ticks.json", ticksJson(*in.run, in.rate_hz));
  const json manifest = {{"format", kViewFormat},
                         {"format_version", kViewFormatVersion},
                         {"kind", "run"},
                         {"grid", gridJson(grid)},
                         {"stored_grid", gridJson(storedGeometry(grid, layers.stride()))},
                         {"stride", layers.stride()},
                         {"layers", layers.entries()},
                         {"vehicle",
                          {{"name", in.vehicle.name},
                           {"footprint_length_m", in.vehicle.footprint_length_m},
                           {"footprint_width_m", in.vehicle.footprint_width_m},
                           {"wheel_radius_m", in.vehicle.wheel_radius_m},
                           {"sinkage_limit", in.vehicle.sinkage_limit},
                           {"pitch_limit_rad", in.vehicle.pitch_limit_rad},
                           {"roll_limit_rad", in.vehicle.roll_limit_rad}}},
                         {"paths", "paths.json"},
                         {"ticks", "ticks.json"},
                         {"summary", "../summary.json"},
                         {"trajectory", "../trajectory.csv"}};
  writeJson(dir / "manifest.json", manifest);
}

void writeRunViewData(const sim::Simulation& sim, const sim::RunResult& r, const Vehicle& vehicle,
                      const fs::path& run_dir) {
  RunViewInputs in;
  in.truth = &sim.world().map();
  in.prior = &sim.prior();
  in.belief = r.belief.get();
  in.run = &r;
  in.vehicle = vehicle;
  in.rate_hz = sim.settings().simulation.rate_hz;
  writeRunViewData(in, run_dir);
}

}  // namespace tp::viewer
