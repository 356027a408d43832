#include "replay_log.hpp"

#include <memory>
#include <nlohmann/json.hpp>

#include "cloud_file.hpp"
#include "tp/diagnostics.hpp"

namespace tp::rgator {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::optional<Pose2> poseFrom(const json& j) {
  if (!j.is_array() || j.size() != 3) return std::nullopt;
  return Pose2{j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

std::optional<double> numberFrom(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number()) return std::nullopt;
  return j.at(key).get<double>();
}

// The meta the simulator writes (`onboard`, simulation.cpp) and `tplan run`'s start and goal.
void readRunMeta(const json& meta, const fs::path& manifest, ReplayLog& log) {
  try {
    const json onboard = meta.value("onboard", json::object());
    log.start = poseFrom(onboard.value("start", meta.value("start", json())));
    log.goal = poseFrom(onboard.value("goal", meta.value("goal", json())));
    log.start_s = numberFrom(onboard, "start_s");
    log.end_s = numberFrom(onboard, "end_s");
    log.rate_hz = numberFrom(onboard, "rate_hz");
    log.map_update_hz = numberFrom(onboard, "map_update_hz");
  } catch (const std::exception& e) {
    throw InputError(manifest.string() + ": meta: " + e.what());
  }
}

}  // namespace

ReplayLog readNativeLog(const fs::path& dir) {
  auto reader = std::make_shared<const perception::SensorLogReader>(dir);
  ReplayLog log;
  log.format = "native";
  log.path = dir;
  for (std::size_t i = 0; i < reader->scanCount(); ++i)
    log.clouds.push_back({reader->scanStamp(i), reader->scanFile(i).string()});
  log.load_cloud = [reader](std::size_t i) {
    CloudLoad c{reader->scan(i), 0};
    c.non_finite = dropNonFinite(c.scan.cloud);
    return c;
  };
  const fs::path soil_file = dir / "soil.csv";
  // One entry per sighting as the vehicle made it (soil() merges sightings with one stamp,
  // e.g. the look-around's), so that the votes are cast in the order they were.
  const auto& sightings = reader->soilSightings();
  for (std::size_t i = 0; i < sightings.size(); ++i)
    log.soil.push_back(
        {sightings[i].stamp_s, soil_file.string() + " sighting " + std::to_string(i)});
  log.load_soil = [reader, soil_file](std::size_t i, const TerrainMap& belief) {
    return toBelief(reader->soilSightings().at(i).labels, *reader->soilGrid(), reader->soilLegend(),
                    belief, soil_file.string());
  };
  log.poses = reader->poses();
  log.poses_name = (dir / "poses.csv").string();
  log.prior_file = reader->priorFile();
  readRunMeta(reader->meta(), dir / "manifest.json", log);
  return log;
}

SoilLabels toBelief(const SoilLabels& seen, const GridGeometry& grid,
                    const std::vector<std::string>& legend, const TerrainMap& belief,
                    const std::string& where) {
  if (seen.empty()) return {};
  if (!belief.hasLabelLayer(layers::kSoilLabel))
    throw InputError(where + ": soil labels, but the prior has no soil_label layer");
  const std::vector<std::string>& to = belief.labelLayer(layers::kSoilLabel).legend;
  std::vector<std::int32_t> index(legend.size(), -1);
  for (std::size_t i = 0; i < legend.size(); ++i)
    for (std::size_t j = 0; j < to.size(); ++j)
      if (legend[i] == to[j]) index[i] = std::int32_t(j);
  const GridGeometry& g = belief.geometry();
  const bool same_grid = grid == g;
  SoilLabels out;
  out.reserve(seen.size());
  for (const auto& [cell, label] : seen) {
    if (label < 0 || std::size_t(label) >= legend.size() || index[std::size_t(label)] < 0)
      throw InputError(where + ": soil label " +
                       (label >= 0 && std::size_t(label) < legend.size()
                            ? "'" + legend[std::size_t(label)] + "'"
                            : std::to_string(label)) +
                       " is not in the prior's soil legend");
    const std::optional<CellIndex> c =
        same_grid ? std::optional(cell) : g.cellAt(grid.cellCenter(cell));
    if (c && g.contains(*c)) out.emplace_back(*c, index[std::size_t(label)]);
  }
  return out;
}

}  // namespace tp::rgator
