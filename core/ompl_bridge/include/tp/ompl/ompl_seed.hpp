#pragma once

#include <cstdint>

namespace tp::ompl_bridge {

// Seeds the generator that OMPL draws every RNG's seed from (ompl::RNG::setSeed), so that the
// OMPL objects made after this call sample the same sequence for the same run seed.
//
// OMPL 1.5.2 keeps one process-wide seed generator. The first call sets it before any RNG
// exists, as OMPL wants; a later call re-seeds it too (its state is the only input to the seeds
// of RNGs made afterwards), which makes each planning call reproducible on its own. OMPL logs an
// error for such a later call ("Changing seed now will not lead to deterministic sampling" —
// true only for RNGs that already exist, which we never reuse), so that message is muted for
// the duration of the call. Not safe while another thread makes OMPL objects.
void seedOmpl(std::uint64_t run_seed);

// The 32-bit seed OMPL gets for a run seed: never 0 (which OMPL refuses).
std::uint32_t omplSeedFor(std::uint64_t run_seed);

}  // namespace tp::ompl_bridge
