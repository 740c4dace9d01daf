// A class's goals as one objective (solve/goal_ratios.h).

#include "solve/goal_ratios.h"

#include <gtest/gtest.h>

#include <cmath>

#include "iastudio/ratio.h"

using namespace iastudio;

TEST(GoalRatios, TheBestValueOfAClassBalancesItsGoals) {
  // Members with goals 1 and 10 (x and x): the valley of the larger ratio is near sqrt(10).
  SearchVariable v;
  v.lo = 1, v.hi = 100;
  v.goals = {{1, 1, 0}, {10, 1, 0}};
  const long best = bestValue(v, v.lo, v.hi, -1);
  EXPECT_EQ(best, 3);  // ratios 3.33 and 3; at 4: 4 and 2.5
  for (long x = 1; x <= 20; ++x)
    EXPECT_LE(compareRatioVectors(sortedRatios(v, best), sortedRatios(v, x)), 0) << x;
  // Offsets and negative scales (x_column = 12 - X) move the valley.
  SearchVariable w;
  w.lo = -50, w.hi = 50;
  w.goals = {{4, -1, 12}};
  EXPECT_EQ(bestValue(w, w.lo, w.hi, -1), 8);
  EXPECT_EQ(bestValue(w, w.lo, w.hi, 1), 7);  // the best odd value: column 5 (ratio 1.25)
}

TEST(GoalRatios, ValuesUnderACapAreExactlyThoseWithEveryRatioUnderIt) {
  SearchVariable v;
  v.lo = -kNoBound, v.hi = kNoBound;
  v.goals = {{3.5, 1, 0}, {6, 1, 2}};
  for (double cap : {1.2, 1.5, 2.0, 3.0}) {
    const auto [lo, hi] = valuesUnderCap(v, cap);
    for (long x = -5; x <= 40; ++x)
      EXPECT_EQ(x >= lo && x <= hi, maxRatio(v, x) <= cap * (1 + 1e-12)) << cap << " " << x;
  }
  // A cap below a goal's best ratio leaves nothing.
  SearchVariable small;
  small.goals = {{0.5, 1, 0}};  // best: x = 1, ratio 2
  const auto [lo, hi] = valuesUnderCap(small, 1.5);
  EXPECT_GT(lo, hi);
}
