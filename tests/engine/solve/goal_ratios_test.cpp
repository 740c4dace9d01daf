// A class's goals as one objective (solve/goal_ratios.h).

#include "solve/goal_ratios.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(GoalRatios, TheBestValueIsExactOnRandomClassesEvenWhereSomeMemberCannotBePositive) {
  // Classes of 2-4 members (scale +-1, offsets -12..12, goals 0.3-15) on domains of up to 40
  // values, some of them keeping a member at 0 or below throughout (an infinite ratio in every
  // point): the best value against every value of the domain, with and without a parity. Before
  // the regions by finite members, such a class took the domain's end (x0 = 5 of 3..5 for
  // goals 4.1 on X and 5.75 on 3 - X, where X = 4 makes the finite ratio 1.03, not 1.21).
  std::mt19937 rng(41);
  auto uniform = [&](long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng); };
  int someInfinite = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    SearchVariable v;
    v.lo = uniform(-20, 20), v.hi = v.lo + uniform(0, 40);
    for (long k = uniform(2, 4); k > 0; --k)
      v.goals.push_back({0.3 + 0.1 * static_cast<double>(uniform(0, 147)), uniform(0, 1) ? 1 : -1,
                         uniform(-12, 12)});
    bool infinite = false;
    for (const GoalMember& m : v.goals) {
      bool positiveSomewhere = false;
      for (long x = v.lo; x <= v.hi; ++x) positiveSomewhere |= m.scale * x + m.offset >= 1;
      infinite |= !positiveSomewhere;
    }
    someInfinite += infinite;
    for (const int parity : {-1, 0, 1}) {
      if (parity >= 0 && v.lo == v.hi && (v.lo & 1) != parity) continue;
      const long best = bestValue(v, v.lo, v.hi, parity);
      ASSERT_GE(best, v.lo);
      ASSERT_LE(best, v.hi);
      if (parity >= 0) {
        ASSERT_EQ(best & 1, parity);
      }
      for (long x = v.lo; x <= v.hi; ++x) {
        if (parity >= 0 && (x & 1) != parity) continue;
        ASSERT_LE(compareRatioVectors(sortedRatios(v, best), sortedRatios(v, x)), 0)
            << "trial " << trial << " parity " << parity << " best " << best << " x " << x
            << " domain " << v.lo << ".." << v.hi << " goals " << [&] {
                 std::string t;
                 for (const GoalMember& m : v.goals)
                   t += std::to_string(m.goal) + "*(" + std::to_string(m.scale) + "X+" +
                        std::to_string(m.offset) + ") ";
                 return t;
               }();
      }
    }
  }
  EXPECT_GT(someInfinite, 300);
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
