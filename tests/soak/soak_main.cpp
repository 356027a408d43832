// tp_soak: the soak test of issue 11 (tests/soak/README.md). Exit code 0 when the run passed,
// 1 when it failed (the pipeline stopped, a collision, a stall, resident growth beyond the
// bound, or fewer goals or repairs than asked for), 2 on bad input.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "soak_run.hpp"
#include "tp/diagnostics.hpp"

namespace {

// What a run must at least have done for its memory figures to mean anything.
struct Minimums {
  long goals = 1;
  long repairs = 1;
};

std::string shortfall(const tp::soak::SoakReport& r, const Minimums& m) {
  if (!r.failure.empty()) return r.failure;
  if (r.goals_reached < m.goals)
    return std::to_string(r.goals_reached) + " goals reached, fewer than " +
           std::to_string(m.goals);
  if (r.repairs < m.repairs)
    return std::to_string(r.repairs) + " repairs, fewer than " + std::to_string(m.repairs);
  return "";
}

void printText(const tp::soak::SoakReport& r) {
  std::printf(
      "ticks %ld (%.0f s simulated) in %.1f s wall\n"
      "goals reached %ld, seeds %ld, repairs %ld, re-seeds %ld, backtracks %ld, map changes %ld\n"
      "resident KiB: start %ld, after warm-up (tick %ld) %ld, max %ld, end %ld; growth %ld, "
      "bound %ld; trend %.1f KiB per 1e5 ticks; peak %ld\n"
      "heap in use KiB: after warm-up %ld, max %ld, end %ld; growth %ld, bound %ld; trend %.1f "
      "KiB per 1e5 ticks\n"
      "tick ms: mean %.4f, max %.1f; digest %s\n",
      r.ticks, r.sim_time_s, r.wall_s, r.goals_reached, r.seeds, r.repairs, r.reseeds, r.backtracks,
      r.map_changes, r.rss.start_kib, r.warmup_ticks, r.rss.after_warmup_kib, r.rss.max_kib,
      r.rss.end_kib, r.rss.growth(), r.bound_kib, r.rss.slope_kib_per_1e5, r.rss_peak_kib,
      r.heap.after_warmup_kib, r.heap.max_kib, r.heap.end_kib, r.heap.growth(), r.heap_bound_kib,
      r.heap.slope_kib_per_1e5, r.tick_ms_mean, r.tick_ms_max, r.digest.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  tp::soak::SoakOptions o;
  o.config = TP_SOAK_CONFIG;
  Minimums minimums;
  double bound_mib = double(o.bound_kib) / 1024.0;
  bool json = false;
  CLI::App app{"Soak test: a long simulated patrol of the hybrid pipeline with map changes"};
  app.add_option("--ticks", o.ticks, "pipeline ticks at 100 Hz")->check(CLI::Range(1L, 1L << 40));
  app.add_option("--seed", o.seed, "seed of the map, the planners and the map changes");
  app.add_option("--config", o.config, "the soak's world and pipeline")->check(CLI::ExistingFile);
  app.add_option("--warmup", o.warmup_ticks,
                 "ticks before the resident-memory baseline (default: a tenth, >= 5000)")
      ->check(CLI::Range(0L, 1L << 40));
  app.add_option("--sample-every", o.sample_every, "ticks between resident-memory samples")
      ->check(CLI::Range(1L, 1L << 40));
  app.add_option("--bound-mib", bound_mib,
                 "allowed growth of the heap in use and of resident memory after the warm-up (plus "
                 "the quarantine under ASan) [MiB]")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--event-period", o.events.period_s, "simulated seconds between map changes")
      ->check(CLI::Range(0.01, 1e6));
  app.add_option("--min-goals", minimums.goals, "fail with fewer goals reached");
  app.add_option("--min-repairs", minimums.repairs, "fail with fewer repairs");
  app.add_option("--progress", o.progress_every, "ticks between progress lines on stderr");
  app.add_option("--samples-csv", o.samples_csv,
                 "write the memory samples (tick, rss_kib, heap_kib) to this file");
  app.add_flag("--unwrapped-yaw", o.unwrapped_yaw,
               "give the pipeline the vehicle's yaw unwrapped (as the simulator does)");
  app.add_flag("--json", json, "print the summary as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is no error; bad options are bad input
  }
  o.bound_kib = long(bound_mib * 1024.0);
  try {
    tp::soak::SoakReport r = tp::soak::runSoak(o);
    r.failure = shortfall(r, minimums);
    if (json)
      std::cout << tp::soak::toJson(r).dump(2) << "\n";
    else
      printText(r);
    if (!r.failure.empty()) std::fprintf(stderr, "tp_soak: FAILED: %s\n", r.failure.c_str());
    return r.failure.empty() ? 0 : 1;
  } catch (const tp::InputError& e) {
    std::fprintf(stderr, "tp_soak: %s\n", e.what());
    return 2;
  }
}
