// Counted levels (solve/counted_levels.h): the levels the level method leaves to others, with
// each level's count kept as a row; against enumeration on tie-heavy random problems, alone and
// from where the level method stopped.

#include "solve/counted_levels.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "iastudio/ratio.h"
#include "solve/level_search.h"
#include "support/search_enumeration.h"
#include "support/search_variables.h"

using namespace iastudio;

namespace {

SearchVariable goal(double g, long lo = 1, long hi = 12) { return test::withGoal(g, lo, hi); }

}  // namespace

TEST(CountedLevels, WhichOfTwoTiedEntriesStaysIsLeftToTheNextLevel) {
  // a + b = 7 with goals 3.5: one sits at 3, the other at 4 (8/7 either way); c = a with goal 3
  // decides, a level further down: a = 3, b = 4.
  SearchProblem p;
  p.vars = {goal(3.5), goal(3.5), goal(3)};
  p.rows.push_back({{{0, 1}, {1, 1}}, 7, 7, false, 0});
  p.rows.push_back({{{0, 1}, {2, -1}}, 0, 0, false, 0});
  const SearchResult r = countedLevelSearch(p, {6, 1, 6}, CountedLevelLimits{});
  ASSERT_EQ(r.status, SearchStatus::Optimal);
  EXPECT_EQ(*r.best, (std::vector<long>{3, 4, 3}));
}

TEST(CountedLevels, FewestCurvesOfGoalOneAtTwoWhereParityForcesSome) {
  // Three paved triangles in a row, each "sum even", curves of goal 1 (x >= 1): each triangle
  // needs one curve at 2, and a curve shared by two triangles serves both; the chain a - b - c
  // of shared curves lets two curves at 2 serve all three (a shared one and an outer one),
  // where the level method alone cannot say which.
  SearchProblem p;
  for (int k = 0; k < 7; ++k) p.vars.push_back(goal(1, 1, 3));
  // Triangles (0, 1, 2), (2, 3, 4), (4, 5, 6): curves 2 and 4 shared.
  for (const auto& t : {std::vector<int>{0, 1, 2}, {2, 3, 4}, {4, 5, 6}}) {
    SearchRow row;
    for (int k : t) row.terms.push_back({k, 1});
    row.lo = 4, row.even = true, row.residue = 0;
    p.rows.push_back(row);
  }
  const auto all = test::enumerate(p);
  ASSERT_TRUE(all);
  const SearchResult r = countedLevelSearch(p, all->worst, CountedLevelLimits{});
  ASSERT_EQ(r.status, SearchStatus::Optimal);
  EXPECT_EQ(compareRatioVectors(problemRatios(p, *r.best), all->best), 0);
  long atTwo = 0;
  for (long v : *r.best) atTwo += v == 2;
  EXPECT_EQ(atTwo, 2);
}

TEST(CountedLevels, AgreesWithEnumerationOn800TieHeavyRandomProblems) {
  // Rows of every kind over 2 to 5 of 2 to 7 variables, goals mostly from {1, 2, 3} (ties at
  // every level), some variables with two goals (one of them sometimes mirrored), some without;
  // half start from the worst point, half from where a level method with no fallback budget
  // stopped.
  std::mt19937 rng(20261224);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int solved = 0, proved = 0, fromLevels = 0, levelsStopped = 0;
  for (int trial = 0; trial < 800; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    SearchProblem p;
    const int n = uniform(2, 7);
    for (int j = 0; j < n; ++j) {
      SearchVariable v;
      v.lo = uniform(0, 1), v.hi = v.lo + uniform(3, n <= 5 ? 6 : 4);
      const int goals = uniform(0, 5) == 0 ? 0 : uniform(0, 4) == 0 ? 2 : 1;
      for (int g = 0; g < goals; ++g) {
        // A second member is sometimes mirrored (an equality class x_b = 10 - x_a).
        const int scale = g == 1 && uniform(0, 1) ? -1 : 1;
        v.goals.push_back(
            {uniform(0, 9) < 7 ? static_cast<double>(uniform(1, 3)) : uniform(4, 40) / 4.0, scale,
             scale < 0 ? 10 : 0});
      }
      p.vars.push_back(v);
    }
    for (int r = uniform(1, 4); r > 0; --r) {
      if (auto row = test::randomSearchRow(uniform, n, 2, -3, 8)) p.rows.push_back(*row);
    }
    const auto all = test::enumerate(p);
    if (!all) continue;
    SearchResult r;
    if (trial % 2 == 0) {
      r = countedLevelSearch(p, all->worst, CountedLevelLimits{});
    } else {
      LevelSearchLimits none;
      none.fallbackNodes = 1;
      LevelSearchState state;
      const SearchResult levels = levelSearch(p, all->worst, none, &state);
      ASSERT_TRUE(levels.best && satisfies(p, *levels.best));
      if (levels.status == SearchStatus::Optimal) continue;
      ++levelsStopped;
      fromLevels += state.settledEntries > 0;
      r = countedLevelSearch(p, *levels.best, CountedLevelLimits{}, &state);
    }
    ++solved;
    ASSERT_TRUE(r.best && satisfies(p, *r.best));
    if (r.status != SearchStatus::Optimal) continue;
    ++proved;
    EXPECT_EQ(compareRatioVectors(problemRatios(p, *r.best), all->best), 0);
  }
  std::cout << solved << " solved, " << proved << " proved, " << levelsStopped
            << " from a stopped level method (" << fromLevels << " with levels settled)\n";
  EXPECT_GT(solved, 250);
  EXPECT_EQ(proved, solved);  // small boxes: every question is decided
  EXPECT_GT(levelsStopped, 20);
  EXPECT_GE(fromLevels, 3);
}
