// The exact lexicographic branch and bound on small problems (solve/lexicographic_search.h).

#include "solve/lexicographic_search.h"

#include <gtest/gtest.h>

#include "iastudio/ratio.h"

using namespace iastudio;

namespace {
SearchVariable goal(double g, long lo = 1, long hi = 50) {
  SearchVariable v;
  v.lo = lo, v.hi = hi;
  v.goals = {{g, 1, 0}};
  return v;
}
}  // namespace

TEST(LexicographicSearch, ATJunctionSpreadsTheDeviationOverItsCurves) {
  // a = b + c with goals 10, 3, 3: the optimum is a = 8, b = c = 4 (every ratio at most 4/3),
  // not a = 6 (ratio 5/3) nor b + c = 10.
  SearchProblem p;
  p.vars = {goal(10), goal(3), goal(3)};
  p.rows.push_back({{{0, 1}, {1, -1}, {2, -1}}, 0, 0, false, 0});
  const SearchResult r = lexicographicSearch(p, SearchLimits{});
  ASSERT_EQ(r.status, SearchStatus::Optimal);
  EXPECT_EQ(*r.best, (std::vector<long>{8, 4, 4}));
}

TEST(LexicographicSearch, AnIncumbentIsKeptUnlessSomethingStrictlyBetterExists) {
  SearchProblem p;
  p.vars = {goal(10), goal(3), goal(3)};
  p.rows.push_back({{{0, 1}, {1, -1}, {2, -1}}, 0, 0, false, 0});
  const std::vector<long> optimum = {8, 4, 4};
  const SearchResult same = lexicographicSearch(p, SearchLimits{}, &optimum);
  EXPECT_EQ(same.status, SearchStatus::Optimal);
  EXPECT_FALSE(same.improved);
  const std::vector<long> worse = {6, 3, 3};
  const SearchResult better = lexicographicSearch(p, SearchLimits{}, &worse);
  EXPECT_TRUE(better.improved);
  EXPECT_EQ(*better.best, optimum);
}

TEST(LexicographicSearch, NoPointIsAProofAndTheNodeLimitIsNot) {
  SearchProblem p;
  p.vars = {goal(2, 1, 3), goal(2, 1, 3)};
  p.rows.push_back({{{0, 1}, {1, 1}}, 7, kOpenRow, false, 0});
  EXPECT_EQ(lexicographicSearch(p, SearchLimits{}).status, SearchStatus::Infeasible);
  SearchProblem q;
  for (int k = 0; k < 12; ++k) q.vars.push_back(goal(2.5 + k, 1, 40));
  for (int k = 0; k + 1 < 12; ++k) q.rows.push_back({{{k, 1}, {k + 1, 1}}, 4, kOpenRow, true, 1});
  SearchLimits tight;
  tight.nodes = 3;
  EXPECT_EQ(lexicographicSearch(q, tight).status, SearchStatus::Stopped);
}
