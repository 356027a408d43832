#pragma once

#include <vector>

#include "results_io.hpp"

namespace tp::bench {

// Puts the shards of one bench back together: they must share the config hash and the commit,
// be shards 0/N ... N-1/N of one N each exactly once, and hold exactly the trials k with
// k mod N = I. The result is what the unsharded run writes (shard 0/1), apart from the
// run-specific fields; its run lists the shard directories. Throws InputError saying which
// shard is missing, given twice or from another config.
Results mergeShards(const std::vector<Results>& shards);

}  // namespace tp::bench
