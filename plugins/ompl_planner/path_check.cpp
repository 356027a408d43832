#include "path_check.hpp"

#include <cmath>
#include <sstream>

#include "tp/motion/primitive_sampler.hpp"

namespace tp::plugins {

namespace {

constexpr double kPoseTolerance = 1e-6;  // m and rad: steering ends on the next state

std::string str(const Pose2& p) {
  std::ostringstream o;
  o.precision(6);
  o << "(" << p.x << ", " << p.y << ", " << p.yaw << ")";
  return o.str();
}

bool samePose(const Pose2& a, const Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) <= kPoseTolerance &&
         std::abs(wrapAngle(a.yaw - b.yaw)) <= kPoseTolerance;
}

// Why the edge `p` to `b` fails, or "" — with the validity evaluator's verdict in `e`.
std::string edgeProblem(const Primitive& p, const Pose2& b, double r_min,
                        const EdgeEvaluator& validity, EdgeEvaluation& e) {
  for (const PrimitiveSegment& s : p.segments)
    if (std::abs(s.curvature) > 1.0 / r_min + 1e-9)
      return "curvature " + std::to_string(s.curvature) + " 1/m exceeds 1/R_min";
  if (!samePose(primitiveEnd(p), b)) return "the steering primitive does not end on the state";
  e = validity.evaluate(p);
  if (!e.admissible) return e.reason + " (" + e.check + ") at s = " + std::to_string(e.at_s) + " m";
  return "";
}

void append(Path& path, const Primitive& edge, double s0) {
  Path piece = samplePrimitive(edge, CheckedPath::kSampleStep);
  // The shared state is kept from the edge that leaves it: a sample carries the curvature of
  // the motion that follows it.
  if (!path.empty() && !piece.empty()) path.pop_back();
  for (PathSample& q : piece) q.s += s0, path.push_back(q);
}

}  // namespace

CheckedPath checkPath(const ompl::geometric::PathGeometric& solution, const PathCheckInputs& in) {
  namespace bridge = ompl_bridge;
  CheckedPath out;
  const std::size_t n = solution.getStateCount();
  if (n == 0) return out.problem = "the planner returned an empty path", out;
  const Pose2 first = bridge::PrimitiveStateSpace::pose(solution.getState(0));
  const Pose2 last = bridge::PrimitiveStateSpace::pose(solution.getState(n - 1));
  if (!samePose(first, in.start)) return out.problem = "the path does not start at the start", out;
  if (!samePose(last, in.goal)) return out.problem = "the path does not end at the goal", out;
  const double r_min = in.space->primitives().turningRadius();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const auto* a = solution.getState(i);
    const auto* b = solution.getState(i + 1);
    Primitive edge = in.space->drivenPrimitive(a, b);
    EdgeEvaluation checked;
    const std::string why =
        edgeProblem(edge, bridge::PrimitiveStateSpace::pose(b), r_min, *in.validity, checked);
    if (!why.empty()) {
      out.problem = "edge " + std::to_string(i) + " of " + std::to_string(n - 1) + " from " +
                    str(bridge::PrimitiveStateSpace::pose(a)) + " to " +
                    str(bridge::PrimitiveStateSpace::pose(b)) + " is not drivable: " + why;
      return out;
    }
    const EdgeEvaluation j = in.terrain == in.validity ? checked : in.terrain->evaluate(edge);
    out.terrain_admissible = out.terrain_admissible && j.admissible;
    out.terrain_cost += j.cost;  // +inf once the terrain evaluator rejects an edge
    append(out.path, edge, out.length_m);
    out.length_m += edge.length();
    out.edges.push_back(std::move(edge));
  }
  if (out.path.empty()) out.path.push_back({first, 0.0, 0.0, false});  // start == goal
  out.valid = true;
  return out;
}

}  // namespace tp::plugins
