#include <gtest/gtest.h>

#include "soil_votes.hpp"
#include "tp/map/layer.hpp"

namespace tp::perception {
namespace {

TEST(SoilVotes, ThePriorCountsAsItsVotes) {
  SoilVotes v(4, 3, 1);
  EXPECT_EQ(v.vote(0, 2, 0), 0);  // 1 : 1, the current label stays
  EXPECT_EQ(v.vote(0, 2, 0), 2);  // 2 : 1
  EXPECT_EQ(v.vote(0, 0, 2), 2);  // 2 : 2, stays
  EXPECT_EQ(v.vote(0, 0, 2), 0);  // 3 : 2
}

TEST(SoilVotes, HeavierPriorNeedsMoreObservations) {
  SoilVotes v(1, 3, 3);
  std::int32_t label = 1;
  for (int i = 0; i < 3; ++i) label = v.vote(0, 2, label);
  EXPECT_EQ(label, 1);
  EXPECT_EQ(v.vote(0, 2, label), 2);
}

TEST(SoilVotes, UnknownPriorTakesTheFirstObservationAndTiesGoToTheLowestLabel) {
  SoilVotes v(2, 4, 1);
  EXPECT_EQ(v.vote(1, 3, kUnknownLabel), 3);
  SoilVotes w(1, 4, 0);
  EXPECT_EQ(w.vote(0, 3, 1), 3);  // a prior with no weight: 1 : 0 for label 3
  EXPECT_EQ(w.vote(0, 2, 0), 2);  // 3 and 2 tie, the current label 0 is not among them
}

TEST(SoilVotes, SaturationKeepsTheMajority) {
  SoilVotes v(1, 2, 0);
  std::int32_t label = kUnknownLabel;
  for (int i = 0; i < 70000; ++i) label = v.vote(0, 0, label);
  for (int i = 0; i < 1000; ++i) label = v.vote(0, 1, label);
  EXPECT_EQ(label, 0);
}

}  // namespace
}  // namespace tp::perception
