// Steering, sampling and lattice generation, side by side with OMPL 1.5.2 where OMPL has the
// same function. Run: build/bin/tp_bench --benchmark_filter='Dubins|ReedsShepp|Sample|Lattice'
// (docs/performance.md). Pairs: 4096 random ones in a 100 m square, R = 1.5 m, half of them
// within 6 m of each other; the same pairs for ours and OMPL's. The steering kernels alone:
// --benchmark_filter='^BM_Two'.
#include <benchmark/benchmark.h>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "tp/motion/dubins_solver.hpp"
#include "tp/motion/lattice_generator.hpp"
#include "tp/motion/paired_trig.hpp"
#include "tp/motion/primitive_sampler.hpp"
#include "tp/motion/reeds_shepp_solver.hpp"
#include "tp/random/portable_draws.hpp"

namespace {

namespace ob = ompl::base;

constexpr double kRadius = 1.5;
constexpr std::size_t kPairs = 4096;  // a power of two: the index wraps with a mask

struct Pairs {
  std::vector<tp::Pose2> from, to;
};

// Runs `query(i)` over the pairs in turn, one per benchmark iteration.
template <class Query>
void eachPair(benchmark::State& state, Query query) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(query(i));
    i = (i + 1) & (kPairs - 1);
  }
}

const Pairs& pairs() {
  static const Pairs p = [] {
    Pairs out;
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> pos(0.0, 100.0), yaw(-M_PI, M_PI), near(-6.0, 6.0);
    for (std::size_t i = 0; i < kPairs; ++i) {
      const tp::Pose2 a{pos(rng), pos(rng), yaw(rng)};
      out.from.push_back(a);
      out.to.push_back(i % 2 ? tp::Pose2{pos(rng), pos(rng), yaw(rng)}
                             : tp::Pose2{a.x + near(rng), a.y + near(rng), yaw(rng)});
    }
    return out;
  }();
  return p;
}

// The same pairs as OMPL states.
struct OmplPairs {
  std::shared_ptr<ob::SE2StateSpace> space;
  std::vector<ob::State*> from, to;
  explicit OmplPairs(std::shared_ptr<ob::SE2StateSpace> s, const Pairs& source = pairs())
      : space(std::move(s)) {
    for (std::size_t i = 0; i < kPairs; ++i) {
      from.push_back(make(source.from[i]));
      to.push_back(make(source.to[i]));
    }
  }
  ~OmplPairs() {
    for (auto* s : from) space->freeState(s);
    for (auto* s : to) space->freeState(s);
  }
  ob::State* make(const tp::Pose2& p) {
    ob::State* s = space->allocState();
    s->as<ob::SE2StateSpace::StateType>()->setXY(p.x, p.y);
    s->as<ob::SE2StateSpace::StateType>()->setYaw(p.yaw);
    return s;
  }
};

void BM_DubinsShortestPath_TerrainPlanner(benchmark::State& state) {
  const tp::DubinsSolver solver(kRadius);
  const Pairs& p = pairs();
  eachPair(state, [&](std::size_t i) { return solver.shortestPath(p.from[i], p.to[i]); });
}
BENCHMARK(BM_DubinsShortestPath_TerrainPlanner);

void BM_DubinsDistance_TerrainPlanner(benchmark::State& state) {
  const tp::DubinsSolver solver(kRadius);
  const Pairs& p = pairs();
  eachPair(state, [&](std::size_t i) { return solver.distance(p.from[i], p.to[i]); });
}
BENCHMARK(BM_DubinsDistance_TerrainPlanner);

void BM_DubinsShortestPath_OMPL(benchmark::State& state) {
  auto space = std::make_shared<ob::DubinsStateSpace>(kRadius);
  const OmplPairs p(space);
  eachPair(state, [&](std::size_t i) { return space->dubins(p.from[i], p.to[i]); });
}
BENCHMARK(BM_DubinsShortestPath_OMPL);

// The same pairs in a shuffled order, so that near and far pairs no longer alternate (branch
// predictors learn the alternation; a planner's queries follow no such pattern).
const Pairs& shuffledPairs() {
  static const Pairs p = [] {
    Pairs out = pairs();
    std::mt19937_64 rng(7);
    for (std::size_t i = kPairs - 1; i > 0; --i) {  // Fisher-Yates on the raw draws
      const std::size_t j = rng() % (i + 1);
      std::swap(out.from[i], out.from[j]);
      std::swap(out.to[i], out.to[j]);
    }
    return out;
  }();
  return p;
}

void BM_DubinsShortestPathShuffled_TerrainPlanner(benchmark::State& state) {
  const tp::DubinsSolver solver(kRadius);
  const Pairs& p = shuffledPairs();
  eachPair(state, [&](std::size_t i) { return solver.shortestPath(p.from[i], p.to[i]); });
}
BENCHMARK(BM_DubinsShortestPathShuffled_TerrainPlanner);

void BM_DubinsShortestPathShuffled_OMPL(benchmark::State& state) {
  auto space = std::make_shared<ob::DubinsStateSpace>(kRadius);
  const OmplPairs p(space, shuffledPairs());
  eachPair(state, [&](std::size_t i) { return space->dubins(p.from[i], p.to[i]); });
}
BENCHMARK(BM_DubinsShortestPathShuffled_OMPL);

// The kernels behind a query (tp/motion/paired_trig.hpp): sin and cos of two angles and atan2
// of two vectors, against the C library doing the same.
struct Angles {
  std::vector<double> a, b;
};

const Angles& angles() {
  static const Angles out = [] {
    Angles r;
    std::mt19937_64 rng(5);
    auto draw = [&] { return tp::uniformDraw(rng, -M_PI, M_PI); };
    for (std::size_t i = 0; i < kPairs; ++i) {
      r.a.push_back(draw());
      r.b.push_back(draw());
    }
    return r;
  }();
  return out;
}

void BM_TwoSinCos_Paired(benchmark::State& state) {
  const Angles& x = angles();
  eachPair(state, [&](std::size_t i) {
    return tp::motion::pairedSinCos(tp::motion::Pair{x.a[i], x.b[i]});
  });
}
BENCHMARK(BM_TwoSinCos_Paired);

void BM_TwoSinCos_Libm(benchmark::State& state) {
  const Angles& x = angles();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(std::sin(x.a[i]));
    benchmark::DoNotOptimize(std::cos(x.a[i]));
    benchmark::DoNotOptimize(std::sin(x.b[i]));
    benchmark::DoNotOptimize(std::cos(x.b[i]));
    i = (i + 1) & (kPairs - 1);
  }
}
BENCHMARK(BM_TwoSinCos_Libm);

void BM_TwoAtan2_Paired(benchmark::State& state) {
  const Angles& x = angles();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = (i + 1) & (kPairs - 1);
    benchmark::DoNotOptimize(tp::motion::pairedAtan2(tp::motion::Pair{x.a[i], x.a[j]},
                                                     tp::motion::Pair{x.b[i], x.b[j]}));
    i = j;
  }
}
BENCHMARK(BM_TwoAtan2_Paired);

void BM_TwoAtan2_Libm(benchmark::State& state) {
  const Angles& x = angles();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = (i + 1) & (kPairs - 1);
    benchmark::DoNotOptimize(std::atan2(x.a[i], x.b[i]));
    benchmark::DoNotOptimize(std::atan2(x.a[j], x.b[j]));
    i = j;
  }
}
BENCHMARK(BM_TwoAtan2_Libm);

void BM_ReedsSheppShortestPath_TerrainPlanner(benchmark::State& state) {
  const tp::ReedsSheppSolver solver(kRadius);
  const Pairs& p = pairs();
  eachPair(state, [&](std::size_t i) { return solver.shortestPath(p.from[i], p.to[i]); });
}
BENCHMARK(BM_ReedsSheppShortestPath_TerrainPlanner);

void BM_ReedsSheppShortestPathShuffled_TerrainPlanner(benchmark::State& state) {
  const tp::ReedsSheppSolver solver(kRadius);
  const Pairs& p = shuffledPairs();
  eachPair(state, [&](std::size_t i) { return solver.shortestPath(p.from[i], p.to[i]); });
}
BENCHMARK(BM_ReedsSheppShortestPathShuffled_TerrainPlanner);

void BM_ReedsSheppShortestPath_OMPL(benchmark::State& state) {
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(kRadius);
  const OmplPairs p(space);
  eachPair(state, [&](std::size_t i) { return space->reedsShepp(p.from[i], p.to[i]); });
}
BENCHMARK(BM_ReedsSheppShortestPath_OMPL);

// A 5 m primitive (arc, straight, arc) sampled every 0.05 m into a reused buffer: 103 poses.
void BM_SamplePrimitive5mAt5cm(benchmark::State& state) {
  tp::Primitive p;
  p.start = {1.0, 2.0, 0.3};
  p.segments = {{'L', 1.0 / kRadius, 1.5}, {'S', 0.0, 2.0}, {'R', -1.0 / kRadius, 1.5}};
  tp::Path out;
  tp::samplePrimitive(p, 0.05, out);
  for (auto _ : state) {
    tp::samplePrimitive(p, 0.05, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["poses"] = double(out.size());
}
BENCHMARK(BM_SamplePrimitive5mAt5cm);

void BM_LatticeGeneration(benchmark::State& state) {
  const int bins = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(tp::generateLattice({0.5, bins, 2}, 3.06, true));
}
BENCHMARK(BM_LatticeGeneration)->Arg(16)->Arg(32)->Unit(benchmark::kMillisecond);

// The radius that makes other generators run for hours: 50 m on a 5 cm grid, 32 headings.
void BM_LatticeGenerationLargeRadius(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(tp::generateLattice({0.05, 32, 4}, 50.0, true));
}
BENCHMARK(BM_LatticeGenerationLargeRadius)->Unit(benchmark::kMillisecond);

}  // namespace
