// The propagating dive (solve/feasibility_dive.h): its pause, where a caller tries another way
// to a point part way through a dive and the dive goes on where it was.

#include "solve/feasibility_dive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/search_variables.h"

using namespace iastudio;

namespace {

// Twenty variables with goals under one loose row: propagation decides none of them, so the
// dive takes one node per variable.
SearchProblem twentyFree() {
  SearchProblem p;
  SearchRow sum;
  for (int k = 0; k < 20; ++k) {
    p.vars.push_back(test::withGoal(2 + k % 5, 1, 30));
    sum.terms.push_back({k, 1});
  }
  sum.lo = 20, sum.hi = kOpenRow;
  p.rows.push_back(sum);
  return p;
}

}  // namespace

TEST(FeasibilityDive, APauseIsCalledOnceAndEitherStopsTheDiveOrLetsItGoOn) {
  const Eliminated reduced = eliminateEqualities(twentyFree());
  const SearchResult plain = feasibilityDive(reduced, INFINITY, SearchLimits{});
  ASSERT_TRUE(plain.best.has_value());
  ASSERT_GT(plain.nodes, 5);
  int calls = 0;
  const DivePause goOn{5, [&] { return ++calls, false; }};
  const SearchResult resumed = feasibilityDive(reduced, INFINITY, SearchLimits{}, nullptr, &goOn);
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(resumed.best.has_value());
  EXPECT_EQ(*resumed.best, *plain.best);
  EXPECT_EQ(resumed.nodes, plain.nodes);
  const DivePause stop{5, [&] { return ++calls, true; }};
  const SearchResult stopped = feasibilityDive(reduced, INFINITY, SearchLimits{}, nullptr, &stop);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(stopped.status, SearchStatus::Stopped);
  EXPECT_FALSE(stopped.best.has_value());
  // A pause beyond the dive's length is never called.
  const DivePause late{plain.nodes + 1, [&] { return ++calls, true; }};
  EXPECT_TRUE(feasibilityDive(reduced, INFINITY, SearchLimits{}, nullptr, &late).best.has_value());
  EXPECT_EQ(calls, 2);
}
