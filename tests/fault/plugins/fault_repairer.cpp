// A local repairer that never finds a detour, and fails in the way its `fault` parameter
// names: it throws in repair() or in onMapUpdate(), or overruns every budget it gets (sleeps
// `overrun_s` past it) and reports timed_out, as a repairer that ignores its clock would.
#include <chrono>
#include <stdexcept>
#include <thread>

#include "tp/plugins/plugin_export.hpp"

namespace {

class FaultRepairer final : public tp::LocalRepairer {
 public:
  static tp::ParamSchema schema() {
    return {tp::stringParam("fault", std::string("none"), "how this repairer fails",
                            {"none", "throw_repair", "throw_map_update", "overrun"}),
            tp::numberParam("overrun_s", 0.02, "s", 0.0, 10.0,
                            "how long an overrunning repair sleeps")};
  }
  void configure(const tp::PlannerContext& c) override {
    fault_ = c.params.string("fault");
    overrun_s_ = c.params.number("overrun_s");
  }
  void setBackbone(const tp::Path&, const tp::Pose2&) override {}
  void onMapUpdate(const std::vector<tp::CellRegion>&) override {
    if (fault_ == "throw_map_update")
      throw std::runtime_error("fault_repairer: injected fault in onMapUpdate");
  }
  tp::RepairResult repair(const tp::RepairRequest&) override {
    ++calls_;
    // The first call primes the repairer when a backbone is adopted; the faults hit the
    // repairs the triggers ask for.
    if (calls_ > 1 && fault_ == "throw_repair")
      throw std::runtime_error("fault_repairer: injected fault in repair");
    tp::RepairResult r;
    if (calls_ > 1 && fault_ == "overrun") {
      std::this_thread::sleep_for(std::chrono::duration<double>(overrun_s_));
      r.status = {tp::PlanOutcome::timed_out, "fault_repairer: overran its budget"};
      return r;
    }
    r.status = {tp::PlanOutcome::no_path, "fault_repairer: finds no detour"};
    return r;
  }

 private:
  std::string fault_;
  double overrun_s_ = 0.0;
  int calls_ = 0;
};

}  // namespace

TP_PLUGIN(tp::LocalRepairer, FaultRepairer, "fault_repairer", "0.0.1", "fails on purpose (tests)")
