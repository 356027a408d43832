#include "tp/ompl/motion_evaluator.hpp"

#include <bit>
#include <cstdint>

namespace tp::ompl_bridge {

MotionEvaluator::MotionEvaluator(std::shared_ptr<const PrimitiveStateSpace> space,
                                 const EdgeEvaluator& evaluator, std::size_t capacity)
    : space_(std::move(space)), evaluator_(&evaluator), capacity_(capacity) {}

bool MotionEvaluator::Key::operator==(const Key& o) const {
  return from.x == o.from.x && from.y == o.from.y && from.yaw == o.from.yaw && to.x == o.to.x &&
         to.y == o.to.y && to.yaw == o.to.yaw;
}

std::size_t MotionEvaluator::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (double v : {k.from.x, k.from.y, k.from.yaw, k.to.x, k.to.y, k.to.yaw}) {
    h ^= std::bit_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  }
  return std::size_t(h);
}

EdgeEvaluation MotionEvaluator::evaluate(const ompl::base::State* from,
                                         const ompl::base::State* to) const {
  const Key key{PrimitiveStateSpace::pose(from), PrimitiveStateSpace::pose(to)};
  {
    std::lock_guard lock(mutex_);
    if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  }
  // Outside the lock: the integration is the expensive part and is const.
  EdgeEvaluation e = evaluator_->evaluate(space_->primitive(from, to));
  std::lock_guard lock(mutex_);
  ++evaluations_;
  if (memo_.size() >= capacity_) memo_.clear();
  memo_.emplace(key, e);
  return e;
}

EdgeEvaluation MotionEvaluator::checkPose(const ompl::base::State* state) const {
  return evaluator_->checkPose(PrimitiveStateSpace::pose(state));
}

std::size_t MotionEvaluator::evaluations() const {
  std::lock_guard lock(mutex_);
  return evaluations_;
}

}  // namespace tp::ompl_bridge
