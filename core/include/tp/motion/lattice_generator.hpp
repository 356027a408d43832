#pragma once

#include <vector>

#include "tp/motion/heading_set.hpp"
#include "tp/motion/lattice_primitive.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp {

// What a generated lattice looks like (SPEC §4): grid resolution, heading bins, and how many
// bins a single primitive may turn.
struct LatticeSpec {
  double resolution_m = 0.5;
  int heading_bins = 16;
  int max_turn_bins = 2;
};

// Forward primitives: from every heading, one straight to the nearest lattice point along it
// and, for each heading change of 1..max_turn_bins bins either way, the shortest single-turn
// motion (tp/motion/single_turn.hpp) that ends exactly on a lattice point with a radius of at
// least min_turning_radius_m. The search looks only at lattice points near where that turn's
// tightest version ends, a window whose size depends on the bin angle and the resolution but
// not on the radius, so generation takes about a millisecond for any radius.
// Throws InputError when a heading has no lattice direction or a turn of max_turn_bins
// exceeds 120 degrees.
std::vector<LatticePrimitive> generateForwardPrimitives(const HeadingSet& headings,
                                                        double resolution_m,
                                                        double min_turning_radius_m,
                                                        int max_turn_bins);

// `forward` plus, when allows_reverse, the reverse twin of each: driven backwards from the
// opposite heading along the same curve (curvature and length negated). Ids are renumbered
// 0..n-1 in order.
std::vector<LatticePrimitive> withReverseTwins(const HeadingSet& headings,
                                               std::vector<LatticePrimitive> forward,
                                               bool allows_reverse);

// The lattice of a primitive set: grid-aligned headings, generated primitives.
StateLattice generateLattice(const LatticeSpec& spec, double min_turning_radius_m,
                             bool allows_reverse);

}  // namespace tp
