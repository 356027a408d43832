#pragma once

#include <memory>
#include <string>
#include <utility>

#include "tp/cost/edge_evaluator.hpp"
#include "tp/motion/path_on_lattice.hpp"
#include "tp/motion/path_primitive.hpp"
#include "tp/plugins/global_planner.hpp"

namespace tp::soak {

// The configured global planner, unchanged, keeping its last query and answer: when the
// pipeline stops on a path it rejects, the soak can say what the planner returned.
class RecordingPlanner : public GlobalPlanner {
 public:
  explicit RecordingPlanner(std::shared_ptr<GlobalPlanner> planner)
      : planner_(std::move(planner)) {}

  void configure(const PlannerContext& context) override { planner_->configure(context); }
  PlanResult plan(const PlanRequest& request) override {
    last_request_ = request;
    last_request_.on_improvement = nullptr;
    last_ = planner_->plan(request);
    return last_;
  }
  void onMapUpdate(const std::vector<CellRegion>& changed) override {
    planner_->onMapUpdate(changed);
  }

  const PlanRequest& lastRequest() const { return last_request_; }
  const PlanResult& last() const { return last_; }

 private:
  std::shared_ptr<GlobalPlanner> planner_;
  PlanRequest last_request_;
  PlanResult last_;
};

// The first stretch between lattice states of `path` that `evaluator` rejects, as the hybrid
// pipeline re-checks a backbone ("" when every stretch is admissible).
inline std::string firstRejectedStretch(const Path& path, const StateLattice& lattice,
                                        const EdgeEvaluator& evaluator) {
  for (std::size_t a = 0; a + 1 < path.size();) {
    std::size_t b = a + 1;
    while (b + 1 < path.size() && !onLatticeState(lattice, path[b].pose)) ++b;
    const EdgeEvaluation e = evaluator.evaluate(primitiveAlong(path, a, b));
    if (!e.admissible) {
      const Pose2 &p = path[a].pose, &q = path[b].pose;
      return "samples " + std::to_string(a) + "-" + std::to_string(b) + " of " +
             std::to_string(path.size()) + ", (" + std::to_string(p.x) + ", " +
             std::to_string(p.y) + ", " + std::to_string(p.yaw) + ") to (" + std::to_string(q.x) +
             ", " + std::to_string(q.y) + ", " + std::to_string(q.yaw) + "), " +
             std::to_string(e.at_s) + " m in: " + e.check + ": " + e.reason;
    }
    a = b;
  }
  return "";
}

}  // namespace tp::soak
