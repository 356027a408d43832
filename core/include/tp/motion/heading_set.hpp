#pragma once

#include <array>
#include <optional>
#include <vector>

namespace tp {

// The discrete headings of a state lattice, in [0, 2 pi), counter-clockwise from +x.
//
// gridAligned() spaces them as Nav2 Smac's lattice generator does: towards the cells on the
// perimeter of a square of half-side bins/8 around the origin, so that every heading has a
// straight primitive that ends exactly on a lattice point (uniform 22.5 degree bins have none
// for 22.5 degrees). The gaps are therefore uneven (26.6 and 18.4 degrees for 16 bins).
class HeadingSet {
 public:
  // bins: a multiple of 8 in [8, 64]; throws InputError otherwise.
  static HeadingSet gridAligned(int bins);
  // Headings read from a file, e.g. a Smac lattice's heading_angles: finite, strictly
  // increasing after mapping into [0, 2 pi), at least 4 of them. Throws InputError.
  static HeadingSet fromAngles(const std::vector<double>& angles);

  int size() const { return int(angles_.size()); }
  double angle(int i) const { return angles_.at(i); }
  const std::vector<double>& angles() const { return angles_; }
  // The shortest integer cell step (dx, dy) pointing exactly along heading i, if there is one
  // with |dx|, |dy| <= 16.
  const std::optional<std::array<int, 2>>& direction(int i) const { return directions_.at(i); }
  // The heading closest to yaw (any real angle).
  int nearest(double yaw) const;
  // The heading at angle(i) + pi, or -1 if the set has none (then it cannot reverse).
  int opposite(int i) const { return opposites_.at(i); }
  bool hasOpposites() const;

 private:
  explicit HeadingSet(std::vector<double> angles);

  std::vector<double> angles_;
  std::vector<std::optional<std::array<int, 2>>> directions_;
  std::vector<int> opposites_;
};

}  // namespace tp
