#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/ompl/primitive_state_space.hpp"

namespace tp::ompl_bridge {

// The edge evaluator's verdict on the motion between two OMPL states (the steering primitive of
// the state space), memoised. OMPL asks about the same motion several times in a row — RRT*
// prices every neighbour (the objective) and then checks the cheapest ones (the motion
// validator) — and an evaluation integrates the whole edge, so the validator and the objective
// share one of these when they use the same evaluator. Thread-safe (PRM grows its roadmap and
// searches it from two threads). The memo holds at most `capacity` motions and is dropped when
// full; make a new one after the map changes.
class MotionEvaluator {
 public:
  MotionEvaluator(std::shared_ptr<const PrimitiveStateSpace> space, const EdgeEvaluator& evaluator,
                  std::size_t capacity = 1 << 16);

  EdgeEvaluation evaluate(const ompl::base::State* from, const ompl::base::State* to) const;
  // Admissibility of one state's pose.
  EdgeEvaluation checkPose(const ompl::base::State* state) const;

  const PrimitiveStateSpace& space() const { return *space_; }
  const EdgeEvaluator& evaluator() const { return *evaluator_; }
  std::size_t evaluations() const;  // edges actually integrated (memo misses)

 private:
  struct Key {
    Pose2 from, to;
    bool operator==(const Key& o) const;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };

  std::shared_ptr<const PrimitiveStateSpace> space_;
  const EdgeEvaluator* evaluator_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<Key, EdgeEvaluation, KeyHash> memo_;
  mutable std::size_t evaluations_ = 0;
};

}  // namespace tp::ompl_bridge
