#pragma once

#include <cmath>
#include <cstddef>

#include "tp/geometry/pose.hpp"
#include "tp/motion/state_lattice.hpp"

namespace tp {

// Where two paths may be joined: poses within 1e-6 m and 1e-6 rad are the same state.
bool posesMeet(const Pose2& a, const Pose2& b);
// Whether `pose` is a state of the lattice (to the same tolerance).
bool onLatticeState(const StateLattice& lattice, const Pose2& pose);
// The first sample at or after `from` that is a lattice state at least `ahead_m` of arc length
// past sample `from`; path.size() when there is none.
std::size_t firstLatticeSample(const StateLattice& lattice, const Path& path, std::size_t from,
                               double ahead_m);
// The sample nearest to `pose` (in x, y) among those from `from` up to `window_m` of arc
// length past it.
std::size_t nearestSample(const Path& path, const Pose2& pose, std::size_t from = 0,
                          double window_m = INFINITY);
// nearestSample() for a vehicle that drives the path: the window also ends at the first cusp
// after `from` (a change of `reverse`), so the stretch after a cusp, which often retraces the
// one before it, is matched only once the vehicle has reached the cusp.
std::size_t nearestSampleBeforeCusp(const Path& path, const Pose2& pose, std::size_t from,
                                    double window_m);

}  // namespace tp
