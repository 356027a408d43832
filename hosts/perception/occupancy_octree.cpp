#include "occupancy_octree.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tp::perception {

namespace {

float logOdds(double p) { return float(std::log(p / (1.0 - p))); }

using KeyBox = std::pair<octomap::OcTreeKey, octomap::OcTreeKey>;

KeyBox unitedBox(KeyBox box, const octomap::OcTreeKey& key) {
  for (int a = 0; a < 3; ++a) {
    box.first[a] = std::min(box.first[a], key[a]);
    box.second[a] = std::max(box.second[a], key[a]);
  }
  return box;
}

// The smallest box holding every key (a one-voxel box at key 0 when there is none).
KeyBox boxOf(const std::vector<octomap::OcTreeKey>& keys) {
  if (keys.empty()) return {octomap::OcTreeKey(0, 0, 0), octomap::OcTreeKey(0, 0, 0)};
  KeyBox box{keys.front(), keys.front()};
  for (const octomap::OcTreeKey& key : keys) box = unitedBox(box, key);
  return box;
}

}  // namespace

OccupancyOctree::OccupancyOctree(const MappingParams& p)
    : tree_(p.octree_resolution_m),
      clearing_range_(p.clearing_range_m),
      // A hair above, so that a voxel clamped at exactly clear_max_probability counts.
      clear_log_odds_(logOdds(p.clear_max_probability) + 1e-4f),
      clear_min_free_(p.clear_min_free_voxels),
      prune_every_(p.prune_every_n_scans) {
  tree_.setProbHit(p.prob_hit);
  tree_.setProbMiss(p.prob_miss);
  tree_.setClampingThresMin(p.clamping_min);
  tree_.setClampingThresMax(p.clamping_max);
  tree_.setOccupancyThres(p.occupancy_threshold);
}

int OccupancyOctree::indexOf(double coordinate) const {
  return int(std::floor(coordinate / tree_.getResolution()));
}

void OccupancyOctree::insert(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                             const std::vector<float>& clear_fraction,
                             const Eigen::Vector3f& origin, OctreeUpdate& update) {
  update.became_free.clear();
  update.became_occupied.clear();
  const octomap::point3d o(origin.x(), origin.y(), origin.z());
  keysOf(cloud, clear_fraction, o);
  const KeyBox hit_box = boxOf(hits_);
  update.occupied.reset(hit_box.first, hit_box.second);
  for (const octomap::OcTreeKey& key : hits_) update.occupied.insert(key);
  castRays(o, update);
  applyUpdate(update);
  if (++inserts_ % prune_every_ == 0) {
    tree_.updateInnerOccupancy();
    tree_.prune();
  }
}

void OccupancyOctree::keysOf(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                             const std::vector<float>& clear_fraction, const octomap::point3d& o) {
  hits_.clear();
  ends_.clear();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const octomap::point3d p(cloud[i].x, cloud[i].y, cloud[i].z);
    octomap::OcTreeKey key;
    if (!tree_.coordToKeyChecked(p, key)) continue;
    hits_.push_back(key);
    const double range = (p - o).norm();
    double t = clear_fraction.empty() ? 1.0 : clear_fraction[i];
    if (range * t > clearing_range_) t = clearing_range_ / range;
    if (t <= 0.0) continue;
    if (t < 1.0 && !tree_.coordToKeyChecked(o + (p - o) * float(t), key)) continue;
    ends_.push_back(key);
  }
}

// Every voxel a ray crosses lies in the box of its two ends' voxels, so the box of the sensor's
// voxel and the rays' ends holds them all. computeRayKeys() leaves out the end voxel: the
// return's own, or where the clearing stops. Occupied wins.
void OccupancyOctree::castRays(const octomap::point3d& o, OctreeUpdate& update) {
  KeyBox box = boxOf(ends_);
  ray_ends_.reset(box.first, box.second);
  for (const octomap::OcTreeKey& end : ends_) ray_ends_.insert(end);
  octomap::OcTreeKey sensor;
  const bool inside = tree_.coordToKeyChecked(o, sensor);
  if (inside) box = unitedBox(box, sensor);
  update.free.reset(box.first, box.second);
  if (!inside) return;  // computeRayKeys() would refuse every ray
  for (const octomap::OcTreeKey& end : ray_ends_.keys())
    if (tree_.computeRayKeys(o, tree_.keyToCoord(end), ray_))
      for (const octomap::OcTreeKey& key : ray_)
        if (!update.occupied.contains(key)) update.free.insert(key);
}

// The log-odds before an update is the one after minus the step, except at a clamp, where
// it may have been anywhere up to one step away: there a crossing is assumed if possible.
void OccupancyOctree::applyUpdate(OctreeUpdate& update) {
  const float miss = tree_.getProbMissLog(), hit = tree_.getProbHitLog();
  const float lowest = tree_.getClampingThresMinLog(), highest = tree_.getClampingThresMaxLog();
  const float occupied = tree_.getOccupancyThresLog();
  for (const octomap::OcTreeKey& key : update.free.keys()) {
    const float after = tree_.updateNode(key, false, true)->getLogOdds();
    const float before = after <= lowest ? lowest - miss : after - miss;
    if ((after <= clear_log_odds_ && before > clear_log_odds_) ||
        (after <= occupied && before > occupied))
      update.became_free.push_back(key);
  }
  for (const octomap::OcTreeKey& key : update.occupied.keys()) {
    const float after = tree_.updateNode(key, true, true)->getLogOdds();
    if (after <= occupied) continue;
    const float before = after >= highest ? highest - hit : after - hit;
    if (before <= occupied) update.became_occupied.push_back(key);
  }
}

int OccupancyOctree::bandLow(double z_lo) const {
  return int(std::ceil(z_lo / tree_.getResolution() - 0.5));
}

int OccupancyOctree::bandHigh(double z_hi) const {
  return int(std::floor(z_hi / tree_.getResolution() - 0.5));
}

BandVerdict OccupancyOctree::band(int ix, int iy, int iz_lo, int iz_hi) const {
  int free = 0;
  for (int iz = iz_lo; iz <= iz_hi; ++iz) {
    if (std::abs(iz) >= 32767) continue;  // outside the key space: never observed
    const octomap::OcTreeKey key(octomap::key_type(ix + 32768), octomap::key_type(iy + 32768),
                                 octomap::key_type(iz + 32768));
    const octomap::OcTreeNode* node = tree_.search(key);
    if (!node) continue;
    if (tree_.isNodeOccupied(node)) return BandVerdict::occupied;
    if (node->getLogOdds() <= clear_log_odds_) ++free;
  }
  return free >= clear_min_free_ ? BandVerdict::free : BandVerdict::unknown;
}

}  // namespace tp::perception
