#pragma once

#include <vector>

#include "tp/motion/state_lattice.hpp"
#include "tp/params/param_spec.hpp"
#include "tp/plugins/plugin_context.hpp"

namespace tp {

// Parameters the primitive set plugins share (docs/motion-primitives.md).

// turning_radius_m: R_min in m; 0 = the vehicle's min_turning_radius_m.
ParamSpec turningRadiusParamSpec();
// The radius it gives; InputError when both it and the vehicle's are 0.
double turningRadiusFromParams(const PluginContext& context);

// lattice_resolution_m, heading_bins, lattice_max_turn_bins, lattice_file.
std::vector<ParamSpec> latticeParamSpecs();

// The lattice these parameters describe: generated, or read from lattice_file (relative to the
// config's directory; native or Nav2 Smac JSON). A file defines its own grid; a resolution or
// heading count set explicitly in the config must agree with it.
StateLattice latticeFromParams(const PluginContext& context, double min_turning_radius_m,
                               bool allows_reverse);

}  // namespace tp
