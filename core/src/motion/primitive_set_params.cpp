#include "tp/motion/primitive_set_params.hpp"

#include <cmath>
#include <sstream>

#include "tp/diagnostics.hpp"
#include "tp/motion/lattice_file.hpp"
#include "tp/motion/lattice_generator.hpp"

namespace tp {

namespace {

constexpr const char* kRadius = "turning_radius_m";
constexpr const char* kResolution = "lattice_resolution_m";
constexpr const char* kHeadings = "heading_bins";
constexpr const char* kMaxTurnParam = "lattice_max_turn_bins";
constexpr const char* kFile = "lattice_file";

bool explicitlySet(const ParamValues& p, const char* name) { return !p.where(name).file.empty(); }

std::string at(const ParamValues& p, const char* name) {
  const std::string w = p.where(name).str();
  return w.empty() ? "" : w + ": ";
}

StateLattice fromFile(const PluginContext& c, double r_min, bool reverse) {
  std::filesystem::path file = c.params.string(kFile);
  if (file.is_relative() && !c.config_dir.empty()) file = c.config_dir / file;
  LatticeFile contents = readLatticeFile(file);
  const double res = c.params.number(kResolution);
  if (explicitlySet(c.params, kResolution) && std::abs(res - contents.resolution_m) > 1e-9 * res) {
    std::ostringstream s;
    s << at(c.params, kResolution) << kResolution << " " << res << " m disagrees with the "
      << contents.resolution_m << " m grid of " << file.string()
      << "; leave it out or make them equal";
    throw InputError(s.str());
  }
  const auto bins = c.params.integer(kHeadings);
  if (explicitlySet(c.params, kHeadings) && std::size_t(bins) != contents.heading_angles.size())
    throw InputError(at(c.params, kHeadings) + kHeadings + " " + std::to_string(bins) +
                     " disagrees with the " + std::to_string(contents.heading_angles.size()) +
                     " headings of " + file.string() + "; leave it out or make them equal");
  return latticeFromFile(contents, r_min, reverse);
}

}  // namespace

ParamSpec turningRadiusParamSpec() {
  return numberParam(kRadius, 0.0, "m", 0.0, 1000.0,
                     "minimum turning radius R_min; 0 = the vehicle's min_turning_radius_m");
}

double turningRadiusFromParams(const PluginContext& c) {
  const double given = c.params.number(kRadius);
  if (given > 0.0) return given;
  if (c.vehicle.min_turning_radius_m > 0.0) return c.vehicle.min_turning_radius_m;
  throw InputError(at(c.params, kRadius) + kRadius + " is 0 (use the vehicle's) but vehicle '" +
                   c.vehicle.name + "' gives no min_turning_radius_m; set one of them (> 0 m)");
}

std::vector<ParamSpec> latticeParamSpecs() {
  return {
      numberParam(kResolution, 0.5, "m", 0.01, 10.0, "spacing of lattice positions"),
      integerParam(kHeadings, 16, 8, 64,
                   "lattice headings, a multiple of 8 (grid-aligned as in Nav2 Smac)"),
      integerParam(kMaxTurnParam, 2, 1, 8,
                   "largest heading change of one lattice primitive, in bins"),
      stringParam(kFile, std::string(),
                  "read the lattice primitives from this file (TerrainPlanner or Nav2 Smac "
                  "JSON, relative to the config) instead of generating them"),
  };
}

StateLattice latticeFromParams(const PluginContext& c, double min_turning_radius_m,
                               bool allows_reverse) {
  if (!c.params.string(kFile).empty()) return fromFile(c, min_turning_radius_m, allows_reverse);
  LatticeSpec spec;
  spec.resolution_m = c.params.number(kResolution);
  spec.heading_bins = int(c.params.integer(kHeadings));
  spec.max_turn_bins = int(c.params.integer(kMaxTurnParam));
  return generateLattice(spec, min_turning_radius_m, allows_reverse);
}

}  // namespace tp
