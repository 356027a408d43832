#include "replay_fixtures.hpp"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "ros_params.hpp"
#include "sim_settings.hpp"
#include "tp/io/map_source.hpp"
#include "tp/io/synthetic_terrain.hpp"

namespace tp::rgator::test {

namespace fs = std::filesystem;

std::string worldConfig(const std::string& extra, bool flat) {
  return tp::test::smallJackalScenario(flat ? "0.0" : "0.3", "{oracle: false}") + extra;
}

Loaded::Loaded(const std::string& text) {
  registry.addDirectory(tp::test::pluginDir());
  std::vector<ConfigSection> sections = sim::simSections();
  sections.push_back(replaySection());
  sections.push_back(rosSection());
  config = loadPipelineConfig(dir.write("replay.yaml", text), registry, sections);
}

pcl::PointCloud<pcl::PointXYZ> groundRing(double height, double range, int rings, int per_ring) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int r = 0; r < rings; ++r) {
    const double radius = 1.0 + (range - 1.0) * r / std::max(1, rings - 1);
    for (int k = 0; k < per_ring; ++k) {
      const double a = 2.0 * M_PI * k / per_ring;
      c.push_back({float(radius * std::cos(a)), float(radius * std::sin(a)), float(-height)});
    }
  }
  return c;
}

std::vector<double> stamps(double from, double to, double step) {
  std::vector<double> s;
  for (int i = 0; from + i * step <= to + 1e-9; ++i) s.push_back(from + i * step);
  return s;
}

ManifestLog writeDrivingLog(const fs::path& dir, double duration,
                            const std::vector<double>& cloud_stamps, double speed, double x0,
                            double y0, const std::string& extra_yaml) {
  fs::create_directories(dir / "clouds");
  ManifestLog log;
  {
    std::ofstream poses(dir / "poses.csv");
    poses << "t,x,y,z,roll,pitch,yaw\n";
    for (double t : stamps(0.0, duration, 0.1))
      poses << t << ',' << x0 + speed * t << ',' << y0 << ",0,0,0,0\n";
  }
  std::string yaml =
      "format: terrainplanner-replay-manifest\nversion: 1\nposes: poses.csv\n"
      "sensor_extrinsic: {xyz: [0, 0, 0.5], rpy: [0, 0, 0]}\n" +
      extra_yaml + "clouds:\n";
  const auto ring = groundRing(0.5, 6.0);
  for (std::size_t i = 0; i < cloud_stamps.size(); ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "clouds/%04zu.pcd", i);
    pcl::io::savePCDFileBinary((dir / name).string(), ring);
    log.clouds.push_back(dir / name);
    char line[128];
    std::snprintf(line, sizeof line, "  - {t: %.17g, file: %s}\n", cloud_stamps[i], name);
    yaml += line;
  }
  log.manifest = dir / "manifest.yaml";
  std::ofstream(log.manifest) << yaml;
  return log;
}

TerrainMap truthWithBoulder(const PipelineConfig& config) {
  TerrainMap truth = buildMap(config.map, config.seed);
  FloatLayer& occ = truth.floatLayer(layers::kOccupancy);
  FloatLayer& height = truth.addFloatLayer(layers::kObstacleHeight, 0.0f);
  const GridGeometry& g = truth.geometry();
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix)
      if ((g.cellCenter({ix, iy}) - Eigen::Vector2d(16.0, 8.0)).norm() <= 0.8) {
        occ(ix, iy) = 1.0f;
        height(ix, iy) = 1.2f;
      }
  return truth;
}

}  // namespace tp::rgator::test
