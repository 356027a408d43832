#pragma once

#include <nlohmann/json.hpp>

#include "simulation.hpp"

namespace tp::viewer {

// view/paths.json: the committed path after the seed and after every repair or re-seed, with
// what triggered it and the latency of the tick that produced it (docs/viewer.md).
nlohmann::json plansJson(const sim::RunResult& r, double rate_hz);

// view/ticks.json: the per-tick module timings. Series with one sample per tick (the planner's
// "total", the host's "lidar" and "mapping") are `per_tick`, sample i at t = i / rate_hz; the
// modules that ran on some ticks only (fusion, trigger, repair, ...) are `per_call`, in order.
nlohmann::json ticksJson(const sim::RunResult& r, double rate_hz);

// The tick a snapshot at time t was taken on.
std::size_t tickIndex(double t, double rate_hz);

}  // namespace tp::viewer
