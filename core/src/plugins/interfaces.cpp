// Out-of-line destructors: they anchor each interface's vtable and typeinfo in tp_core, so that
// plugins built with hidden visibility share one definition with the host.
#include <cmath>

#include "tp/plugins/cost_term.hpp"
#include "tp/plugins/global_planner.hpp"
#include "tp/plugins/local_repairer.hpp"
#include "tp/plugins/primitive_set.hpp"

namespace tp {

CostTerm::~CostTerm() = default;
PrimitiveSet::~PrimitiveSet() = default;
GlobalPlanner::~GlobalPlanner() = default;
void GlobalPlanner::onMapUpdate(const std::vector<CellRegion>&) {}
LocalRepairer::~LocalRepairer() = default;

double Primitive::length() const {
  double l = 0.0;
  for (const auto& s : segments) l += std::abs(s.length);
  return l;
}

}  // namespace tp
