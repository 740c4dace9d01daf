// The level method made exact (solve/level_search.h): against enumeration, and on the case
// where a level cannot be settled by itself.

#include "solve/level_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "generators/problem_generators.h"
#include "iastudio/ratio.h"
#include "solve/feasibility_dive.h"
#include "solve/presolve.h"
#include "solve/row_components.h"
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
  LevelSearchState stopped;
  const SearchResult r = levelSearch(p, *first.best, tight, &stopped);
  EXPECT_EQ(r.status, SearchStatus::Stopped);
  EXPECT_FALSE(stopped.throughEveryLevel);  // the time stopped it
  ASSERT_TRUE(satisfies(p, *r.best));
  EXPECT_LE(compareRatioVectors(problemRatios(p, *r.best), problemRatios(p, *first.best)), 0);
}

TEST(LevelSearch, GoesOnBelowALevelItCouldNotSettleAndSaysSo) {
  // Two blocks in one problem: a + b = 7 with goals 3.5 and 3.5 (either a or b stays at 3, ratio
  // 7/6, but not both leave it: which one only the branch and bound decides, here on a budget
  // of one node), and d + e = 20 with goals 10 and 10, started at 9 and 11, whose ratios (1.11,
  // 1.1) lie below that level. Without proof the search still settles the lower levels: d and
  // e reach 10.
  SearchProblem p;
  p.vars = {goal(3.5), goal(3.5), goal(10, 1, 30), goal(10, 1, 30)};
  p.rows.push_back({{{0, 1}, {1, 1}}, 7, 7, false, 0});
  p.rows.push_back({{{2, 1}, {3, 1}}, 20, 20, false, 0});
  const std::vector<long> start = {6, 1, 9, 11};
  LevelSearchLimits limits;
  limits.fallbackNodes = 1;
  LevelSearchState stopped;
  const SearchResult r = levelSearch(p, start, limits, &stopped);
  EXPECT_EQ(r.status, SearchStatus::Stopped);
  ASSERT_TRUE(r.best.has_value());
  ASSERT_TRUE(satisfies(p, *r.best));
  EXPECT_EQ((*r.best)[0] + (*r.best)[1], 7);
  EXPECT_EQ(std::max((*r.best)[0], (*r.best)[1]), 4);
  EXPECT_EQ((*r.best)[2], 10);
  EXPECT_EQ((*r.best)[3], 10);
  // What `stopped` reports is what was proved: no entry settled before the undecided level;
  // and that the search went on through every level after it.
  EXPECT_EQ(stopped.settledEntries, 0u);
  EXPECT_TRUE(stopped.throughEveryLevel);
  // With the branch and bound's full budget the same problem is proved optimal.
  const SearchResult full = levelSearch(p, start, LevelSearchLimits{});
  ASSERT_EQ(full.status, SearchStatus::Optimal);
  EXPECT_EQ(compareRatioVectors(problemRatios(p, *full.best), problemRatios(p, *r.best)), 0);
}

TEST(LevelSearch, WithoutProofItNeverSaysOptimalOn300RandomProblems) {
  // Every check starved (four dive nodes, no lp_solve, one branch-and-bound node), so that
  // many boxes stay undecided and the search goes on without proof. Whatever it returns is a
  // point no worse than its start, and Optimal only where enumeration agrees.
  std::mt19937 rng(977);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int optimal = 0, stoppedButImproved = 0, undecided = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    SearchProblem p;
    const int n = uniform(3, 6);
    for (int j = 0; j < n; ++j) p.vars.push_back(goal(uniform(4, 40) / 4.0, 1, 9));
    for (int r = uniform(2, 4); r > 0; --r) {
      if (auto row = test::randomSearchRow(uniform, n, 2, -4, 12)) p.rows.push_back(*row);
    }
    const auto all = test::enumerate(p);
    if (!all) continue;
    LevelSearchLimits starved;
    starved.nodesPerCheck = 4, starved.fallbackNodes = 1, starved.lpVariables = 0;
    starved.relaxation = uniform(0, 1) == 1;
    const SearchResult r = levelSearch(p, all->worst, starved);
    ASSERT_TRUE(r.best.has_value());
    ASSERT_TRUE(satisfies(p, *r.best));
    const std::vector<double> f = problemRatios(p, *r.best);
    EXPECT_LE(compareRatioVectors(f, problemRatios(p, all->worst)), 0);
    if (r.status == SearchStatus::Optimal) {
      EXPECT_EQ(compareRatioVectors(f, all->best), 0);
      ++optimal;
    } else {
      ++undecided;
      stoppedButImproved += r.improved;
    }
  }
  EXPECT_GT(optimal, 80);
  EXPECT_GT(undecided, 15);
  EXPECT_GT(stoppedButImproved, 4);
  std::cout << optimal << " proved, " << undecided << " stopped (" << stoppedButImproved
            << " of them improved)\n";
}

TEST(LevelSearch, OnASmallPartLpSolveDecidesTheBoxesTheDiveCannot) {
  // The largest part of a generated random problem of 70 variables (unit coefficients, rows
  // anywhere: 53 classes after presolve) whose boxes the dive alone never decided within its
  // 20,000 nodes (5-6 s in all). Paused early for lp_solve, the search proves the optimum in
  // fewer dive nodes than one box's budget.
  bench::RandomShape shape;
  shape.variables = 70, shape.local = false, shape.unitCoefficients = true, shape.seed = 1031;
  const Presolved pre = presolve(bench::randomProblem(shape).problem);
  ASSERT_FALSE(pre.infeasible);
  const std::vector<RowComponent> parts = rowComponents(pre.problem);
  const auto largest = std::max_element(
      parts.begin(), parts.end(),
      [](const RowComponent& a, const RowComponent& b) { return a.vars.size() < b.vars.size(); });
  ASSERT_NE(largest, parts.end());
  const SearchProblem& p = largest->problem;
  ASSERT_GE(p.vars.size(), 40u);
  const SearchResult first = feasibilityDive(p, SearchLimits{});
  ASSERT_TRUE(first.best.has_value());
  const SearchResult r = levelSearch(p, *first.best, LevelSearchLimits{});
  ASSERT_EQ(r.status, SearchStatus::Optimal);
  ASSERT_TRUE(satisfies(p, *r.best));
  EXPECT_LT(r.nodes, 20000);
  std::cout << p.vars.size() << " variables: optimal with " << r.nodes << " dive nodes\n";
}
