#include "mapping_params.hpp"

#include <array>
#include <cmath>
#include <functional>

#include "tp/diagnostics.hpp"

namespace tp::perception {

namespace {

// One table of fields, so that reading, writing and range checks cannot drift apart.
struct NumberField {
  const char* name;
  double MappingParams::*field;
};
struct IntegerField {
  const char* name;
  int MappingParams::*field;
};

constexpr std::array kNumbers{
    NumberField{"min_range_m", &MappingParams::min_range_m},
    NumberField{"max_range_m", &MappingParams::max_range_m},
    NumberField{"voxel_leaf_m", &MappingParams::voxel_leaf_m},
    NumberField{"octree_resolution_m", &MappingParams::octree_resolution_m},
    NumberField{"clearing_range_m", &MappingParams::clearing_range_m},
    NumberField{"prob_hit", &MappingParams::prob_hit},
    NumberField{"prob_miss", &MappingParams::prob_miss},
    NumberField{"clamping_min", &MappingParams::clamping_min},
    NumberField{"clamping_max", &MappingParams::clamping_max},
    NumberField{"occupancy_threshold", &MappingParams::occupancy_threshold},
    NumberField{"clear_max_probability", &MappingParams::clear_max_probability},
    NumberField{"obstacle_min_height_m", &MappingParams::obstacle_min_height_m},
    NumberField{"obstacle_max_height_m", &MappingParams::obstacle_max_height_m},
    NumberField{"hit_depth_m", &MappingParams::hit_depth_m},
    NumberField{"ground_radius_m", &MappingParams::ground_radius_m},
    NumberField{"ground_step_m", &MappingParams::ground_step_m},
    NumberField{"ground_slope", &MappingParams::ground_slope},
    NumberField{"residual_spacing_m", &MappingParams::residual_spacing_m},
    NumberField{"residual_prior_cells", &MappingParams::residual_prior_cells},
    NumberField{"residual_max_m", &MappingParams::residual_max_m},
    NumberField{"elevation_noise_sd_m", &MappingParams::elevation_noise_sd_m},
    NumberField{"elevation_noise_sd_per_m", &MappingParams::elevation_noise_sd_per_m},
    NumberField{"mahalanobis_gate", &MappingParams::mahalanobis_gate},
    NumberField{"elevation_update_threshold_m", &MappingParams::elevation_update_threshold_m},
};
constexpr std::array kIntegers{
    IntegerField{"octree_every_n_scans", &MappingParams::octree_every_n_scans},
    IntegerField{"prune_every_n_scans", &MappingParams::prune_every_n_scans},
    IntegerField{"clear_min_free_voxels", &MappingParams::clear_min_free_voxels},
    IntegerField{"soil_prior_votes", &MappingParams::soil_prior_votes},
    IntegerField{"region_tile_cells", &MappingParams::region_tile_cells},
};

// "FILE:LINE:COLUMN: " where a parameter was written in a file, "" for a default or a struct
// built in code.
using Where = std::function<std::string(const std::string&)>;
std::string nowhere(const std::string&) { return {}; }

[[noreturn]] void rejectAt(const Where& where, const std::string& name, double value,
                           const std::string& rule) {
  throw InputError(where(name) + "mapping." + name + " = " + messageNumber(value) + ": " + rule);
}

void checkRange(const Where& where, const ParamSpec& spec, double value) {
  const bool ok = std::isfinite(value) && (!spec.min || value >= *spec.min) &&
                  (!spec.max || value <= *spec.max);
  if (!ok) rejectAt(where, spec.name, value, "must be in " + spec.allowedRange());
}

// The rules that involve two fields; each names the one a user would change.
void checkCrossFields(const MappingParams& p, const Where& where) {
  const auto reject = [&where](const std::string& name, double value, const std::string& rule) {
    rejectAt(where, name, value, rule);
  };
  if (p.max_range_m <= p.min_range_m)
    reject("max_range_m", p.max_range_m,
           "must exceed mapping.min_range_m (" + messageNumber(p.min_range_m) + " m)");
  if (p.clearing_range_m > p.max_range_m)
    reject("clearing_range_m", p.clearing_range_m,
           "must not exceed mapping.max_range_m (" + messageNumber(p.max_range_m) + " m)");
  if (!(p.clamping_min < p.prob_miss && p.prob_miss < 0.5))
    reject("prob_miss", p.prob_miss,
           "must be in (mapping.clamping_min = " + messageNumber(p.clamping_min) + ", 0.5)");
  if (!(0.5 < p.prob_hit && p.prob_hit < p.clamping_max))
    reject("prob_hit", p.prob_hit,
           "must be in (0.5, mapping.clamping_max = " + messageNumber(p.clamping_max) + ")");
  if (!(p.clamping_min < p.occupancy_threshold && p.occupancy_threshold < p.clamping_max))
    reject("occupancy_threshold", p.occupancy_threshold,
           "must lie between mapping.clamping_min and mapping.clamping_max");
  // Below the clamp no voxel can ever get there, and no cell would ever be cleared.
  if (!(p.clamping_min <= p.clear_max_probability &&
        p.clear_max_probability < p.occupancy_threshold))
    reject("clear_max_probability", p.clear_max_probability,
           "must be in [mapping.clamping_min = " + messageNumber(p.clamping_min) +
               ", mapping.occupancy_threshold = " + messageNumber(p.occupancy_threshold) + ")");
  // The band must hold at least one voxel centre whatever the ground's offset in its voxel.
  if (p.obstacle_max_height_m - p.obstacle_min_height_m < p.octree_resolution_m)
    reject("obstacle_max_height_m", p.obstacle_max_height_m,
           "must exceed mapping.obstacle_min_height_m by at least mapping.octree_resolution_m (" +
               messageNumber(p.octree_resolution_m) + " m)");
}

}  // namespace

const ParamSchema& MappingParams::schema() {
  const MappingParams d;
  static const ParamSchema s{
      numberParam("min_range_m", d.min_range_m, "m", 0.0, 10.0,
                  "returns nearer than this (the vehicle itself) are dropped"),
      numberParam("max_range_m", d.max_range_m, "m", 0.1, 500.0,
                  "returns farther than this are dropped"),
      numberParam("voxel_leaf_m", d.voxel_leaf_m, "m", 0.01, 2.0,
                  "pcl::VoxelGrid leaf size, in the map frame, before any fusion"),
      numberParam("octree_resolution_m", d.octree_resolution_m, "m", 0.02, 2.0,
                  "OctoMap leaf size; a whole multiple of the map's cell size"),
      numberParam("clearing_range_m", d.clearing_range_m, "m", 0.0, 500.0,
                  "free space is ray-cast this far; farther returns only mark their endpoint"),
      integerParam("octree_every_n_scans", d.octree_every_n_scans, 1, 100,
                   "the octree integrates every n-th scan (the mosaic every scan)"),
      integerParam("prune_every_n_scans", d.prune_every_n_scans, 1, 10000,
                   "octree inserts between two prunings of the octree"),
      numberParam("prob_hit", d.prob_hit, "1", 0.5, 1.0, "OctoMap hit probability"),
      numberParam("prob_miss", d.prob_miss, "1", 0.0, 0.5, "OctoMap miss probability"),
      numberParam("clamping_min", d.clamping_min, "1", 0.001, 0.5,
                  "OctoMap lower clamping probability"),
      numberParam("clamping_max", d.clamping_max, "1", 0.5, 0.999,
                  "OctoMap upper clamping probability"),
      numberParam("occupancy_threshold", d.occupancy_threshold, "1", 0.0, 1.0,
                  "a voxel above this probability is occupied"),
      numberParam("clear_max_probability", d.clear_max_probability, "1", 0.0, 1.0,
                  "a band voxel at or below this is confidently free"),
      integerParam("clear_min_free_voxels", d.clear_min_free_voxels, 1, 1000,
                   "confidently free band voxels needed to clear a cell"),
      numberParam("obstacle_min_height_m", d.obstacle_min_height_m, "m", 0.0, 10.0,
                  "occupied voxels from this height above the ground are obstacles"),
      numberParam("obstacle_max_height_m", d.obstacle_max_height_m, "m", 0.0, 50.0,
                  "occupied voxels above this height (overhangs) are ignored"),
      numberParam("hit_depth_m", d.hit_depth_m, "m", 0.0, 1.0,
                  "returns are binned this much farther from the sensor, horizontally"),
      numberParam("ground_radius_m", d.ground_radius_m, "m", 0.0, 5.0,
                  "a cell's height is checked against the observed cells this close"),
      numberParam("ground_step_m", d.ground_step_m, "m", 0.0, 5.0,
                  "a cell this much higher than its neighbours allow is not ground"),
      numberParam("ground_slope", d.ground_slope, "m/m", 0.0, 100.0,
                  "steepest rise of the ground relative to the prior's, from cell to cell"),
      numberParam("residual_spacing_m", d.residual_spacing_m, "m", 0.01, 100.0,
                  "the prior's error seen on ground cells is interpolated on nodes this far apart"),
      numberParam("residual_prior_cells", d.residual_prior_cells, "1", 0.0, 1e6,
                  "weight of the prior (no error) at each node, in observed ground cells"),
      numberParam("residual_max_m", d.residual_max_m, "m", 0.0, 1000.0,
                  "ground cells farther than this from the prior do not correct it"),
      numberParam("elevation_noise_sd_m", d.elevation_noise_sd_m, "m", 1e-4, 10.0,
                  "height noise sd of a return: a in sd = a + b * range"),
      numberParam("elevation_noise_sd_per_m", d.elevation_noise_sd_per_m, "m/m", 0.0, 1.0,
                  "growth of the height noise sd with range: b in sd = a + b * range"),
      numberParam("mahalanobis_gate", d.mahalanobis_gate, "1", 0.5, 100.0,
                  "a return farther than this many sd from a cell's estimate is another surface"),
      numberParam("elevation_update_threshold_m", d.elevation_update_threshold_m, "m", 0.0, 10.0,
                  "elevation changes up to this are not written to the belief"),
      integerParam("soil_prior_votes", d.soil_prior_votes, 0, 30000,
                   "weight of the prior soil label, in observations"),
      integerParam("region_tile_cells", d.region_tile_cells, 0, 100000,
                   "0: one changed box per layer; N: one per N x N-cell tile with changes"),
  };
  return s;
}

MappingParams MappingParams::fromParams(const ParamValues& values) {
  const Where where = [&values](const std::string& name) {
    const std::string mark = values.where(name).str();
    return mark.empty() ? mark : mark + ": ";
  };
  MappingParams p;
  for (const NumberField& f : kNumbers) p.*f.field = values.number(f.name);
  for (const IntegerField& f : kIntegers) {
    const std::int64_t v = values.integer(f.name);
    checkRange(where, *schema().find(f.name), double(v));  // before narrowing to int
    p.*f.field = int(v);
  }
  p.check(where);
  return p;
}

ParamValues MappingParams::toParams() const {
  ParamValues v;
  for (const NumberField& f : kNumbers) v.set(f.name, this->*f.field);
  for (const IntegerField& f : kIntegers) v.set(f.name, std::int64_t(this->*f.field));
  return v;
}

void MappingParams::validate() const { check(nowhere); }

void MappingParams::check(const std::function<std::string(const std::string&)>& where) const {
  for (const NumberField& f : kNumbers) checkRange(where, *schema().find(f.name), this->*f.field);
  for (const IntegerField& f : kIntegers) checkRange(where, *schema().find(f.name), this->*f.field);
  checkCrossFields(*this, where);
}

}  // namespace tp::perception
