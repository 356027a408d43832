#include "tp/ompl/ompl_seed.hpp"

#include <ompl/util/RandomNumbers.h>

#include "tp/ompl/ompl_log.hpp"
#include "tp/random/portable_draws.hpp"

namespace tp::ompl_bridge {

std::uint32_t omplSeedFor(std::uint64_t run_seed) {
  // splitmix64: neighbouring run seeds give unrelated OMPL seeds.
  const auto s = std::uint32_t(streamSeed(run_seed, 0));
  return s == 0 ? 1u : s;
}

void seedOmpl(std::uint64_t run_seed) {
  const ScopedOmplLogLevel quiet(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(omplSeedFor(run_seed));
}

}  // namespace tp::ompl_bridge
