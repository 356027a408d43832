#pragma once

#include <string>
#include <vector>

#include "tp/geometry/pose.hpp"
#include "tp/motion/heading_set.hpp"
#include "tp/motion/lattice_primitive.hpp"

namespace tp {

// One edge of the lattice: the state it leads to (successors) or comes from (predecessors),
// and the primitive that drives it.
struct LatticeTransition {
  LatticeState state;
  const LatticePrimitive* primitive = nullptr;
};

// A state lattice (SPEC §4): positions on a grid of `resolution` m aligned with the world
// origin, headings from a HeadingSet, and translation-invariant primitives per start heading.
// Successors of s are s + each primitive that starts at s's heading; predecessors are the
// exact inverse (s - each primitive that ends at s's heading), so a backward search (D* Lite)
// and a forward one see the same edges.
class StateLattice {
 public:
  // Checks every primitive: headings in range, segments no tighter than min_turning_radius_m,
  // no reverse segment unless allows_reverse, and an end exactly (1e-9 m, 1e-9 rad) on its
  // lattice state. Throws InputError naming the primitive. `notes` are kept for the user (what
  // a loader skipped, for example).
  StateLattice(double resolution_m, HeadingSet headings, double min_turning_radius_m,
               bool allows_reverse, std::vector<LatticePrimitive> primitives,
               std::vector<std::string> notes = {});
  // Moves keep the primitives' addresses (the index points into them); copies would not.
  StateLattice(StateLattice&&) = default;
  StateLattice& operator=(StateLattice&&) = default;
  StateLattice(const StateLattice&) = delete;
  StateLattice& operator=(const StateLattice&) = delete;

  double resolution() const { return resolution_; }
  const HeadingSet& headings() const { return headings_; }
  double minTurningRadius() const { return min_turning_radius_; }
  bool allowsReverse() const { return allows_reverse_; }
  const std::vector<LatticePrimitive>& primitives() const { return primitives_; }
  const std::vector<std::string>& notes() const { return notes_; }

  // Primitives that start (resp. end) at heading h.
  const std::vector<const LatticePrimitive*>& departing(int heading) const;
  const std::vector<const LatticePrimitive*>& arriving(int heading) const;

  void successors(const LatticeState& s, std::vector<LatticeTransition>& out) const;
  void predecessors(const LatticeState& s, std::vector<LatticeTransition>& out) const;
  std::vector<LatticeTransition> successors(const LatticeState& s) const;
  std::vector<LatticeTransition> predecessors(const LatticeState& s) const;

  Pose2 pose(const LatticeState& s) const;
  // The lattice state nearest to a pose (position rounded to the grid, nearest heading).
  LatticeState nearestState(const Pose2& pose) const;
  // A primitive placed in the world: `primitive` driven from state `from`.
  Primitive motion(const LatticeState& from, const LatticePrimitive& primitive) const;

 private:
  void check(const LatticePrimitive& p) const;

  double resolution_;
  HeadingSet headings_;
  double min_turning_radius_;
  bool allows_reverse_;
  std::vector<LatticePrimitive> primitives_;
  std::vector<std::string> notes_;
  std::vector<std::vector<const LatticePrimitive*>> departing_, arriving_;
};

}  // namespace tp
