#include "shard_merge.hpp"

#include <algorithm>
#include <map>

namespace tp::bench {

namespace {

std::string name(const Results& r) { return r.dir.string(); }

void checkSameBench(const std::vector<Results>& shards) {
  const Results& first = shards.front();
  for (const Results& s : shards) {
    if (s.meta.config_hash != first.meta.config_hash)
      throw InputError("bench-merge: " + name(s) + " has config hash " + s.meta.config_hash +
                       " but " + name(first) + " has " + first.meta.config_hash +
                       ": shards of different bench configs cannot be merged");
    if (s.meta.commit != first.meta.commit)
      throw InputError("bench-merge: " + name(s) + " was built from commit " + s.meta.commit +
                       " but " + name(first) + " from " + first.meta.commit +
                       ": rerun the shards with one build");
    if (s.meta.shard.count != first.meta.shard.count)
      throw InputError("bench-merge: " + name(s) + " is shard " + s.meta.shard.str() + " but " +
                       name(first) + " is shard " + first.meta.shard.str() +
                       ": all shards must split the trials the same way (one N)");
  }
}

void checkCoverage(const std::vector<Results>& shards) {
  const int n = shards.front().meta.shard.count;
  std::map<int, const Results*> seen;
  for (const Results& s : shards) {
    auto [it, fresh] = seen.emplace(s.meta.shard.index, &s);
    if (!fresh)
      throw InputError("bench-merge: shard " + s.meta.shard.str() + " is given twice (" +
                       name(*it->second) + " and " + name(s) + ")");
  }
  std::string missing;
  for (int i = 0; i < n; ++i)
    if (!seen.count(i))
      missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(n);
  if (!missing.empty())
    throw InputError("bench-merge: missing shard" +
                     std::string(missing.find(',') == std::string::npos ? " " : "s ") + missing +
                     " (have " + std::to_string(seen.size()) + " of " + std::to_string(n) + ")");
  for (const Results& s : shards) {
    const Shard& sh = s.meta.shard;
    std::size_t expected = 0;
    for (std::size_t k = 0; k < s.meta.total_trials; ++k) expected += sh.contains(k);
    if (s.rows.size() != expected)
      throw InputError("bench-merge: " + name(s) + " (shard " + sh.str() + ") holds " +
                       std::to_string(s.rows.size()) + " trials, its share is " +
                       std::to_string(expected) + ": an incomplete or edited shard");
    for (const TrialRow& r : s.rows)
      if (!sh.contains(r.trial) || r.trial >= s.meta.total_trials)
        throw InputError("bench-merge: " + name(s) + " (shard " + sh.str() + ") holds trial " +
                         std::to_string(r.trial) + ", which belongs to shard " +
                         std::to_string(r.trial % std::size_t(sh.count)) + "/" +
                         std::to_string(sh.count));
  }
}

}  // namespace

Results mergeShards(const std::vector<Results>& shards) {
  if (shards.empty()) throw InputError("bench-merge: no shard directories given");
  checkSameBench(shards);
  checkCoverage(shards);
  Results out;
  out.meta = shards.front().meta;
  out.meta.shard = {0, 1};
  double wall = 0;
  for (const Results& s : shards) {
    out.rows.insert(out.rows.end(), s.rows.begin(), s.rows.end());
    out.run.merged_from.push_back(s.dir.string());
    wall = std::max(wall, s.run.wall_time_s);
  }
  std::sort(out.rows.begin(), out.rows.end(),
            [](const TrialRow& a, const TrialRow& b) { return a.trial < b.trial; });
  out.run.wall_time_s = wall;  // the shards ran side by side: the longest of them
  out.run.jobs = 0;
  for (const Results& s : shards) out.run.jobs += s.run.jobs;
  out.run.config_file = shards.front().run.config_file;
  out.run.machine = shards.front().run.machine;
  out.run.date = shards.front().run.date;
  return out;
}

}  // namespace tp::bench
