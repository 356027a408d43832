// A global planner that plans a straight line at heading 0 (from lattice state to lattice
// state, so that the pipeline's re-check accepts it on open ground) or fails in the way its
// `fault` parameter names: it throws or calls std::abort() in plan(), or throws in
// onMapUpdate().
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "tp/plugins/plugin_export.hpp"

namespace {

class FaultPlanner final : public tp::GlobalPlanner {
 public:
  static tp::ParamSchema schema() {
    return {tp::stringParam("fault", std::string("none"), "how this planner fails",
                            {"none", "throw_plan", "abort_plan", "throw_map_update"})};
  }
  void configure(const tp::PlannerContext& c) override { fault_ = c.params.string("fault"); }
  tp::PlanResult plan(const tp::PlanRequest& request) override {
    if (fault_ == "throw_plan") throw std::runtime_error("fault_planner: injected fault");
    if (fault_ == "abort_plan") std::abort();
    tp::PlanResult r;
    r.status = tp::PlanStatus::success();
    const double length = request.goal.x - request.start.x;
    const int steps = std::max(1, int(std::ceil(std::abs(length) / 0.1)));
    for (int i = 0; i <= steps; ++i) {
      const double s = std::abs(length) * i / steps;
      r.path.push_back({{request.start.x + length * i / steps, request.start.y, 0.0}, s, 0.0});
    }
    r.length_m = r.cost = std::abs(length);
    return r;
  }
  void onMapUpdate(const std::vector<tp::CellRegion>&) override {
    if (fault_ == "throw_map_update")
      throw std::runtime_error("fault_planner: injected fault in onMapUpdate");
  }

 private:
  std::string fault_;
};

}  // namespace

TP_PLUGIN(tp::GlobalPlanner, FaultPlanner, "fault_planner", "0.0.1", "fails on purpose (tests)")
