// Mapping cost per LiDAR scan (SPEC §6: ~17 000 returns at 10 Hz; the simulation must run at
// 30x real time or better, so every stage of a scan has a budget of a few ms in all).
// A vehicle drives at 1 m/s (0.1 m per scan) over a sloped plane with 1 m posts, seen by the
// SPEC §3 LiDAR: 16 channels over +-15 deg, 1080 azimuths over 270 deg, 30 m, 2 cm noise.
// Arguments: octree resolution [cm], clearing range [m], sensor height [cm], octree every n,
// region tile [cells] (0: one box per layer).
// Run: build/bin/tp_bench --benchmark_filter=Mapping
#include <benchmark/benchmark.h>

// The mapper's include directory is on the path only where tp_perception is built.
#if __has_include("terrain_mapper.hpp")
#include <random>

#include "../tests/hosts/perception/analytic_scene.hpp"
#include "terrain_mapper.hpp"
#include "tp/random/portable_draws.hpp"

namespace {

using tp::perception::LidarScan;
using tp::perception::MappingParams;
using tp::perception::MappingStats;
using tp::perception::TerrainMapper;

constexpr int kScans = 200;
constexpr double kSlope = 0.03;

struct Drive {
  tp::test::AnalyticScene scene;
  std::vector<LidarScan> scans;
  std::vector<tp::test::Box> prior_obstacles;
};

Drive makeDrive(double sensor_height, const tp::test::LidarModel& lidar) {
  Drive d;
  d.scene.slope_x = kSlope;
  std::mt19937_64 rng(42);
  auto uniform = [&](double lo, double hi) { return tp::uniformDraw(rng, lo, hi); };
  for (int i = 0; i < 60; ++i) {
    const double x = uniform(12.0, 60.0), y = uniform(10.0, 50.0), r = uniform(0.15, 0.3);
    if (std::abs(y - 30.0) < 1.5) continue;  // keep the vehicle's lane clear
    const double g = kSlope * x;
    d.scene.boxes.push_back({{x - r, y - r, g - 1.0}, {x + r, y + r, g + 1.0}});
    if (i % 2 == 0) d.prior_obstacles.push_back(d.scene.boxes.back());
  }
  tp::test::NormalSource noise(7);
  for (int i = 0; i < kScans; ++i) {
    const double x = 10.0 + 0.1 * i;
    const Eigen::Vector3d sensor(x, 30.0, kSlope * x + sensor_height);
    d.scans.push_back(tp::test::scanScene(d.scene, lidar, sensor, 0.002 * i, &noise, 0.1 * i));
  }
  return d;
}

// A coarse prior: flat at 0 (off by the slope almost everywhere), half of the posts known.
tp::TerrainMap makePrior(const Drive& d) {
  tp::TerrainMap map(tp::GridGeometry({0.0, 0.0}, 0.1, 1000, 600));
  map.addFloatLayer(tp::layers::kElevation, 0.0f);
  tp::FloatLayer& occ = map.addFloatLayer(tp::layers::kOccupancy, 0.0f);
  for (const tp::test::Box& b : d.prior_obstacles) {
    const tp::CellRegion r = map.geometry().regionOf(b.lo.head<2>(), b.hi.head<2>());
    for (int iy = r.iy0; iy < r.iy1; ++iy)
      for (int ix = r.ix0; ix < r.ix1; ++ix) occ(ix, iy) = 1.0f;
  }
  return map;
}

// The SPEC §3 LiDAR.
tp::test::LidarModel spec16() {
  tp::test::LidarModel lidar;
  lidar.range_noise_sd_m = 0.02;
  return lidar;
}

// A 128-channel, 1024-azimuth spinning LiDAR (360 deg): ~64 k returns a scan on this scene
// (the rays above the horizon see nothing), issue 9's ingestion budget of 10 ms a cloud.
tp::test::LidarModel dense64k() {
  tp::test::LidarModel lidar = spec16();
  lidar.channels = 128;
  lidar.fov_horizontal_deg = 360.0;
  lidar.azimuth_step_deg = 360.0 / 1024.0;
  return lidar;
}

void mappingScan(benchmark::State& state, const tp::test::LidarModel& lidar) {
  MappingParams p;
  p.octree_resolution_m = 0.01 * double(state.range(0));
  p.clearing_range_m = double(state.range(1));
  p.octree_every_n_scans = int(state.range(3));
  p.region_tile_cells = int(state.range(4));
  const Drive drive = makeDrive(0.01 * double(state.range(2)), lidar);
  const tp::TerrainMap prior = makePrior(drive);
  auto belief = std::make_unique<tp::TerrainMap>(prior);
  auto mapper = std::make_unique<TerrainMapper>(*belief, p);
  MappingStats total;
  std::int64_t region_cells = 0, returns = 0;
  std::size_t next = 0;
  for (auto _ : state) {
    if (next == drive.scans.size()) {  // start the drive again on a fresh map
      state.PauseTiming();
      total.add(mapper->totalStats());
      belief = std::make_unique<tp::TerrainMap>(prior);
      mapper = std::make_unique<TerrainMapper>(*belief, p);
      next = 0;
      state.ResumeTiming();
    }
    returns += std::int64_t(drive.scans[next].cloud.size());
    const auto changes = mapper->integrate(drive.scans[next++]);
    for (const auto& c : changes) region_cells += c.region.cellCount();
  }
  total.add(mapper->totalStats());
  const double n = double(std::max<std::int64_t>(1, total.scans));
  state.counters["returns"] = double(returns) / n;
  state.counters["filtered"] = double(total.points_filtered) / n;
  state.counters["transform_ms"] = total.transform_ms / n;
  state.counters["voxel_ms"] = total.filter_ms / n;
  state.counters["mosaic_ms"] = total.mosaic_ms / n;
  state.counters["ground_ms"] = total.ground_ms / n;
  state.counters["hits_ms"] = total.hits_ms / n;
  state.counters["ground_cells"] = double(total.ground_cells) / n;
  state.counters["elev_checked"] = double(total.elevation_cells_checked) / n;
  state.counters["octree_ms"] = total.octree_ms / n;
  state.counters["project_ms"] = total.projection_ms / n;
  state.counters["total_ms"] = total.total_ms / n;
  state.counters["elev_cells"] = double(total.elevation_cells_changed) / n;
  state.counters["occ_cells"] = double(total.occupancy_cells_changed) / n;
  state.counters["region_cells"] = double(region_cells) / n;
  state.counters["rechecked"] = double(total.columns_rechecked) / n;
  const double octree_scans = double(std::max<std::int64_t>(1, total.octree_scans));
  state.counters["free_voxels"] = double(total.octree_free_voxels) / octree_scans;
  state.counters["occ_voxels"] = double(total.octree_occupied_voxels) / octree_scans;
  state.counters["octree_nodes"] = double(mapper->octree().nodeCount());
}
void BM_MappingScan(benchmark::State& state) { mappingScan(state, spec16()); }
void BM_MappingScan64k(benchmark::State& state) { mappingScan(state, dense64k()); }

// The defaults at the Jackal's mount height (0.35 m, hosts/sim/lidar) first; then the octree
// at every scan and at every third, a finer octree, clearing to the full 30 m, an R-Gator-high
// sensor (2 m), and the changes as 3.2 m tiles.
BENCHMARK(BM_MappingScan)
    ->Args({20, 10, 35, 2, 0})
    ->Args({20, 10, 35, 1, 0})
    ->Args({20, 10, 35, 3, 0})
    ->Args({10, 10, 35, 2, 0})
    ->Args({20, 30, 35, 2, 0})
    ->Args({20, 10, 200, 2, 0})
    ->Args({20, 10, 35, 2, 32})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kScans);
// Issue 9's ingestion budget: one ~64 k-point cloud through the whole mapping, at the Jackal's
// and the R-Gator's mount height, the octree every scan and every second.
BENCHMARK(BM_MappingScan64k)
    ->Args({20, 10, 35, 1, 0})
    ->Args({20, 10, 35, 2, 0})
    ->Args({20, 10, 200, 2, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(kScans);

}  // namespace
#endif
