#include "replay.hpp"

#include <chrono>
#include <thread>

#include "replay_run.hpp"
#include "tp/plan/stopwatch.hpp"

namespace tp::rgator {

const ConfigSection& replaySection() {
  static const ConfigSection s{"replay", &ReplayParams::schema()};
  return s;
}

ReplaySettings ReplaySettings::fromConfig(const PipelineConfig& c) {
  ReplaySettings s;
  s.replay = ReplayParams::fromParams(c.hostSection("replay"));
  s.mapping = perception::MappingParams::fromParams(c.hostSection("mapping"));
  const ParamValues& sim = c.hostSection("simulation");
  s.rate_hz = s.replay.rate_hz > 0 ? s.replay.rate_hz : sim.number("rate_hz");
  s.map_update_hz =
      s.replay.map_update_hz > 0 ? s.replay.map_update_hz : sim.number("map_update_hz");
  return s;
}

Replay::Replay(const PipelineConfig& config, const PluginRegistry& registry, ReplayLog log)
    : config_(&config),
      registry_(&registry),
      settings_(ReplaySettings::fromConfig(config)),
      log_(std::move(log)) {}

ReplayResult Replay::run(const ReplayOptions& options) {
  const auto wall0 = SteadyClock::now();
  ReplayRun run(*config_, *registry_, settings_, log_);
  if (!run.begin()) return run.finish(msSince(wall0) / 1e3);
  const auto paced0 = SteadyClock::now();
  for (long k = 1; run.tickTime(k) <= run.endTime() + 1e-9; ++k) {
    if (options.realtime)
      std::this_thread::sleep_until(
          paced0 + std::chrono::duration_cast<SteadyClock::duration>(
                       std::chrono::duration<double>(run.tickTime(k) - run.startTime())));
    if (!run.tick(k)) break;
  }
  return run.finish(msSince(wall0) / 1e3);
}

}  // namespace tp::rgator
