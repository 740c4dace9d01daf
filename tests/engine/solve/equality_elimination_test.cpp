// Elimination of equalities with unit pivots, and parity rows as equalities
// (solve/equality_elimination.h).

#include "solve/equality_elimination.h"

#include <gtest/gtest.h>

#include <functional>

using namespace iastudio;

namespace {
SearchVariable domain(long lo, long hi) {
  SearchVariable v;
  v.lo = lo, v.hi = hi;
  return v;
}
}  // namespace

TEST(EqualityElimination, EveryPointKeepsTheRowsExactlyWhenItKeptTheOriginal) {
  // a + b = c, c + d = e + 2, a + b + d even and >= 4, over small domains.
  SearchProblem p;
  for (int k = 0; k < 5; ++k) p.vars.push_back(domain(1, 5));
  p.rows.push_back({{{0, 1}, {1, 1}, {2, -1}}, 0, 0, false, 0});
  p.rows.push_back({{{2, 1}, {3, 1}, {4, -1}}, 2, 2, false, 0});
  p.rows.push_back({{{0, 1}, {1, 1}, {3, 1}}, 4, kOpenRow, true, 0});
  const Eliminated e = eliminateEqualities(p);
  ASSERT_FALSE(e.infeasible);
  EXPECT_EQ(e.originalVariables, 5u);
  EXPECT_EQ(e.problem.vars.size(), 6u);  // one helper for the parity row
  int dependent = 0;
  for (char d : e.dependent) dependent += d;
  EXPECT_EQ(dependent, 3);  // three equalities (the parity row's among them), three pivots
  std::vector<long> x(5);
  int kept = 0;
  std::function<void(size_t)> walk = [&](size_t j) {
    if (j == x.size()) {
      const bool original = satisfies(p, x);
      EXPECT_EQ(satisfies(e.problem, extendPoint(p, x)), original);
      kept += original;
      return;
    }
    for (long v = 1; v <= 5; ++v) x[j] = v, walk(j + 1);
  };
  walk(0);
  EXPECT_GT(kept, 10);
}

TEST(EqualityElimination, EqualitiesThatCombineIntoZeroEqualsKAreInfeasible) {
  SearchProblem p;
  p.vars = {domain(-kNoBound, kNoBound), domain(-kNoBound, kNoBound)};
  p.rows.push_back({{{0, 1}, {1, 1}}, 3, 3, false, 0});
  p.rows.push_back({{{0, 1}, {1, 1}}, 4, 4, false, 0});
  EXPECT_TRUE(eliminateEqualities(p).infeasible);
}

TEST(EqualityElimination, ARowIsDividedByTheGcdOfItsCoefficientsBeforeItsPivot) {
  // 2a + 4b = 6 has no unit coefficient; divided by 2 it is a + 2b = 3, pivoting on a.
  SearchProblem p;
  p.vars = {domain(-20, 20), domain(-20, 20)};
  p.rows.push_back({{{0, 2}, {1, 4}}, 6, 6, false, 0});
  const Eliminated e = eliminateEqualities(p);
  ASSERT_FALSE(e.infeasible);
  EXPECT_EQ(e.dependent[0], 1);
  EXPECT_EQ(e.dependent[1], 0);
  for (long a = -20; a <= 20; ++a)
    for (long b = -20; b <= 20; ++b)
      EXPECT_EQ(satisfies(e.problem, {a, b}), a + 2 * b == 3) << a << " " << b;
}

TEST(EqualityElimination, ARowWhoseGcdDoesNotDivideItsRightHandSideIsInfeasible) {
  // After a = b is eliminated, the paved face a + b even becomes 2b - 2k = 1: no integer point.
  SearchProblem p;
  p.vars = {domain(1, 50), domain(1, 50)};
  p.rows.push_back({{{0, 1}, {1, -1}}, 0, 0, false, 0});
  p.rows.push_back({{{0, 1}, {1, 1}}, 4, kOpenRow, true, 1});
  EXPECT_TRUE(eliminateEqualities(p).infeasible);
}

TEST(EqualityElimination, LongRowsArePivotedOnWhenAsked) {
  // One row over 20 variables: an equality left to search by default, a dependent when asked.
  SearchProblem p;
  SearchRow row;
  for (int k = 0; k < 20; ++k) p.vars.push_back(domain(1, 9)), row.terms.push_back({k, 1});
  row.lo = row.hi = 60;
  p.rows.push_back(row);
  auto dependents = [](const Eliminated& e) {
    int n = 0;
    for (char d : e.dependent) n += d;
    return n;
  };
  EXPECT_EQ(dependents(eliminateEqualities(p)), 0);
  EXPECT_EQ(dependents(eliminateEqualities(p, false, 64)), 1);
}
