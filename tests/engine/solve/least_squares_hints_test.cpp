// Where the first search of a large part starts when lp_solve is out of reach
// (solve/least_squares_hints.h): the nearest point to the goals that keeps the equalities, held
// inside the bounds, rounded.

#include "solve/least_squares_hints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include "support/search_variables.h"

using namespace iastudio;
using test::withGoal;

namespace {

SearchRow sumsEqual(std::vector<int> left, std::vector<int> right) {
  SearchRow r;
  for (int k : left) r.terms.push_back({k, 1});
  for (int k : right) r.terms.push_back({k, -1});
  r.lo = r.hi = 0;
  return r;
}

TEST(LeastSquaresHints, GoalsThatKeepTheEqualitiesAreTheirOwnHints) {
  SearchProblem p;
  for (double g : {3.0, 4.0, 7.0, 5.0, 2.0}) p.vars.push_back(withGoal(g));
  p.rows.push_back(sumsEqual({0, 1}, {2}));  // 3 + 4 = 7
  p.rows.push_back(sumsEqual({3, 4}, {2}));  // 5 + 2 = 7
  EXPECT_EQ(leastSquaresHints(p, SearchLimits{}), (std::vector<long>{3, 4, 7, 5, 2}));
}

TEST(LeastSquaresHints, AChainOfMappedFacesMeetsBetweenItsGoalsAndAFixedEnd) {
  // x0 = x1 = ... = x9 (mapped faces one after another), x0 fixed at 10, goals 4 on the rest:
  // the only point keeping the chain is 10 everywhere, whatever the goals say.
  SearchProblem p;
  p.vars.push_back(withGoal(4, 10, 10));
  for (int k = 1; k < 10; ++k) p.vars.push_back(withGoal(4));
  for (int k = 0; k + 1 < 10; ++k) p.rows.push_back(sumsEqual({k}, {k + 1}));
  for (long x : leastSquaresHints(p, SearchLimits{})) EXPECT_EQ(x, 10);
}

TEST(LeastSquaresHints, AVariableThePointPutsOverItsBoundIsHeldThereAndTheOthersMakeUpTheSum) {
  // x0 + x1 = x2, x2 fixed at 12, goals 9 and 3 but x0 at most 5: x0 = 5 and x1 = 7 keep the
  // row; the plain projection (x0 about 8.6, x1 about 3.4) breaks the bound.
  SearchProblem p;
  p.vars.push_back(withGoal(9, 1, 5));
  p.vars.push_back(withGoal(3));
  p.vars.push_back(withGoal(12, 12, 12));
  p.rows.push_back(sumsEqual({0, 1}, {2}));
  EXPECT_EQ(leastSquaresHints(p, SearchLimits{}), (std::vector<long>{5, 7, 12}));
}

TEST(LeastSquaresHints, RoundedHintsMissEachEqualityByLessThanHalfAUnitATerm) {
  // A grid of sums with goals off every solution: the real point keeps every row, so each
  // rounded row misses by at most half a unit per term.
  SearchProblem p;
  std::srand(5);
  for (int k = 0; k < 40; ++k) p.vars.push_back(withGoal(1 + (std::rand() % 90) / 10.0));
  for (int k = 0; k + 3 < 40; k += 2) p.rows.push_back(sumsEqual({k, k + 1}, {k + 2, k + 3}));
  const std::vector<long> x = leastSquaresHints(p, SearchLimits{});
  ASSERT_EQ(x.size(), p.vars.size());
  for (const SearchRow& r : p.rows) {
    long sum = 0;
    for (const auto& [k, a] : r.terms) sum += a * x[static_cast<size_t>(k)];
    EXPECT_LE(std::labs(sum), static_cast<long>(r.terms.size()) / 2);
  }
  for (long v : x) EXPECT_GE(v, 1);
}

}  // namespace
