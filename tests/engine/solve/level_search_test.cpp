// The level method made exact (solve/level_search.h): against enumeration, and on the case
// where a level cannot be settled by itself.

#include "solve/level_search.h"

#include <gtest/gtest.h>

#include <random>

#include "iastudio/ratio.h"
#include "solve/feasibility_dive.h"
#include "support/search_enumeration.h"
#include "support/search_variables.h"

using namespace iastudio;

namespace {

SearchVariable goal(double g, long lo = 1, long hi = 12) { return test::withGoal(g, lo, hi); }

}  // namespace

TEST(LevelSearch, EitherButNotBothLeavesTheLevelToTheBranchAndBound) {
  // a + b = 7 with goals 3.5 and 3.5: one of them sits at 3 (ratio 7/6), the other at 4 (8/7),
  // and neither is forced. c = a with goal 3 decides: a = 3, b = 4.
  SearchProblem p;
  p.vars = {goal(3.5), goal(3.5), goal(3)};
  p.rows.push_back({{{0, 1}, {1, 1}}, 7, 7, false, 0});
  p.rows.push_back({{{0, 1}, {2, -1}}, 0, 0, false, 0});
  const std::vector<long> start = {6, 1, 6};
  const SearchResult r = levelSearch(p, start, LevelSearchLimits{});
  ASSERT_EQ(r.status, SearchStatus::Optimal);
  EXPECT_TRUE(r.improved);
  EXPECT_EQ(*r.best, (std::vector<long>{3, 4, 3}));
}

TEST(LevelSearch, AgreesWithEnumerationOn300RandomProblems) {
  // Rows of every kind over 2 to 5 of 2 to 6 variables, coefficients 1 to 3 of either sign,
  // equality classes (several goals on one variable, some mirrored: scale -1), goal-less
  // helpers; each starts from the worst point there is.
  std::mt19937 rng(4242);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int solved = 0, improved = 0, severalGoals = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    SearchProblem p;
    const int n = uniform(2, 6);
    for (int j = 0; j < n; ++j) {
      SearchVariable v;
      v.lo = uniform(0, 2), v.hi = v.lo + uniform(3, n <= 4 ? 9 : 5);
      const int goals = uniform(0, 4) == 0 ? 0 : uniform(0, 3) == 0 ? 2 : 1;
      for (int g = 0; g < goals; ++g) {
        const int scale = g == 1 && uniform(0, 1) ? -1 : 1;
        v.goals.push_back({uniform(4, 40) / 4.0, scale, scale < 0 ? 14 : 0});
      }
      severalGoals += goals > 1;
      p.vars.push_back(v);
    }
    for (int r = uniform(1, 4); r > 0; --r) {
      if (auto row = test::randomSearchRow(uniform, n, 3, -4, 10)) p.rows.push_back(*row);
    }
    const auto all = test::enumerate(p);
    if (!all) continue;
    const SearchResult r = levelSearch(p, all->worst, LevelSearchLimits{});
    ASSERT_EQ(r.status, SearchStatus::Optimal);
    ASSERT_TRUE(satisfies(p, *r.best));
    EXPECT_EQ(compareRatioVectors(problemRatios(p, *r.best), all->best), 0);
    ++solved;
    improved += r.improved;
  }
  EXPECT_GT(solved, 120);
  EXPECT_GT(improved, 150);
  EXPECT_GT(severalGoals, 100);
  std::cout << solved << " solved, " << improved << " improved on the first point, " << severalGoals
            << " variables with two goals\n";
}

TEST(LevelSearch, ANodeLimitStopsItWithAPointNoWorseThanItsStart) {
  SearchProblem p;
  for (int k = 0; k < 12; ++k) p.vars.push_back(goal(2.5 + k, 1, 40));
  for (int k = 0; k + 1 < 12; ++k) p.rows.push_back({{{k, 1}, {k + 1, 1}}, 4, kOpenRow, true, 1});
  const SearchResult first = feasibilityDive(p, SearchLimits{});
  ASSERT_TRUE(first.best.has_value());
  LevelSearchLimits tight;
  tight.nodesPerCheck = 1, tight.fallbackNodes = 1;
  tight.limits.deadline = SolveClock::now();
  const SearchResult r = levelSearch(p, *first.best, tight);
  EXPECT_EQ(r.status, SearchStatus::Stopped);
  ASSERT_TRUE(satisfies(p, *r.best));
  EXPECT_LE(compareRatioVectors(problemRatios(p, *r.best), problemRatios(p, *first.best)), 0);
}
