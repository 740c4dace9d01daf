// A point of the continuous relaxation nearest the goals (solve/relaxation_point.h), and the
// integer points found in a box around it (solve/relaxation_dive.h).

#include "solve/relaxation_point.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "generators/problem_generators.h"
#include "solve/equality_elimination.h"
#include "solve/presolve.h"
#include "solve/relaxation_dive.h"
#include "support/search_variables.h"

using namespace iastudio;
using test::withGoal;

namespace {

SearchRow row(std::vector<std::pair<int, long>> terms, long lo, long hi) {
  SearchRow r;
  r.terms = std::move(terms);
  r.lo = lo, r.hi = hi;
  return r;
}

}  // namespace

TEST(RelaxationPoint, SitsAtTheGoalsWhereTheyFitAndMeetsTheRowsWhereTheyDoNot) {
  // x0 + x1 = 10 with goals 3 and 7: the goals themselves.
  SearchProblem fits;
  fits.vars = {withGoal(3), withGoal(7)};
  fits.rows = {row({{0, 1}, {1, 1}}, 10, 10)};
  RelaxationPoint a(fits);
  ASSERT_TRUE(a.ready());
  const std::vector<double> x = a.solve(INFINITY, SearchLimits{});
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0], 3, 1e-2);
  EXPECT_NEAR(x[1], 7, 1e-2);
  // Goals 2 and 2 with x0 <= 3: the row holds, the bound holds, the rest goes to x1.
  SearchProblem meets;
  meets.vars = {withGoal(2, 1, 3), withGoal(2)};
  meets.rows = {row({{0, 1}, {1, 1}}, 10, 10)};
  RelaxationPoint b(meets);
  const std::vector<double> y = b.solve(INFINITY, SearchLimits{});
  ASSERT_EQ(y.size(), 2u);
  EXPECT_NEAR(y[0] + y[1], 10, 1e-2);
  EXPECT_LE(y[0], 3 + 1e-2);
  EXPECT_NEAR(y[1], 7, 2e-2);
}

TEST(RelaxationPoint, ACapNarrowsTheDomainsAndAnEmptyOneHasNoPoint) {
  // x0 + x1 >= 12 with goals 4 and 4: under a cap of 1.5 both are in [3, 6] (ratio 6/4 = 1.5).
  SearchProblem p;
  p.vars = {withGoal(4), withGoal(4)};
  p.rows = {row({{0, 1}, {1, 1}}, 12, kOpenRow)};
  RelaxationPoint r(p);
  const std::vector<double> x = r.solve(1.5, SearchLimits{});
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0] + x[1], 12, 2e-2);
  EXPECT_LE(std::max(x[0], x[1]), 6 + 1e-2);
  // A variable with a goal of 4 and a domain [10, 20] has no value under a cap of 2.
  SearchProblem q;
  q.vars = {withGoal(4, 10, 20)};
  q.rows = {row({{0, 1}}, 0, 100)};
  RelaxationPoint s(q);
  EXPECT_TRUE(s.solve(2, SearchLimits{}).empty());
  EXPECT_FALSE(s.solve(INFINITY, SearchLimits{}).empty());
}

TEST(RelaxationPoint, DomainsOfABoxNarrowTheSameFactorisation) {
  // x0 + x1 = 10 with goals 3 and 7; in the box x0 in [5, 6] the row still holds and x0 sits at
  // the box's side nearest its goal; a box with an empty domain, or of the wrong size, has none.
  SearchProblem p;
  p.vars = {withGoal(3), withGoal(7)};
  p.rows = {row({{0, 1}, {1, 1}}, 10, 10)};
  RelaxationPoint r(p);
  ASSERT_TRUE(r.ready());
  const std::vector<double> x = r.solve({{5, 6}, {1, kNoBound}}, SearchLimits{});
  ASSERT_EQ(x.size(), 2u);
  EXPECT_NEAR(x[0] + x[1], 10, 2e-2);
  EXPECT_NEAR(x[0], 5, 2e-2);
  // The box is not kept: the whole domain again gives the goals.
  const std::vector<double> y = r.solve(INFINITY, SearchLimits{});
  EXPECT_LT(y[0], 4);
  EXPECT_TRUE(r.solve({{5, 4}, {1, 9}}, SearchLimits{}).empty());
  EXPECT_TRUE(r.solve({{5, 6}}, SearchLimits{}).empty());
}

TEST(RelaxationPoint, TheLimitsStopIt) {
  SearchProblem p;
  for (int k = 0; k < 50; ++k) p.vars.push_back(withGoal(2 + k % 7));
  for (int k = 0; k + 1 < 50; ++k) p.rows.push_back(row({{k, 1}, {k + 1, -1}}, 0, 0));
  RelaxationPoint r(p);
  SearchLimits past;
  past.deadline = SolveClock::now() - std::chrono::seconds(1);
  EXPECT_TRUE(r.solve(INFINITY, past).empty());
}

TEST(RelaxationDive, AGeneratedAssemblyHasAnIntegerPointNearItsRelaxationThatKeepsEveryRow) {
  // 60 blocks in 4 layers: mapped, submapped and paved faces, holes, fixed and bounded curves.
  const Problem problem = bench::assemblyProblem(60, 4, 16);
  const Presolved pre = presolve(problem);
  ASSERT_FALSE(pre.infeasible);
  RelaxationPoint relaxation(pre.problem);
  ASSERT_TRUE(relaxation.ready());
  const std::vector<double> x = relaxation.solve(INFINITY, SearchLimits{});
  ASSERT_EQ(x.size(), pre.problem.vars.size());
  const auto point = relaxationDive(pre.problem, x, INFINITY, SearchLimits{});
  ASSERT_TRUE(point.has_value());
  EXPECT_TRUE(satisfies(pre.problem, *point));
  // Near it: every variable within the widest box's reach of its relaxed value.
  for (size_t k = 0; k < x.size(); ++k) EXPECT_LE(std::abs((*point)[k] - x[k]), 4.0) << k;
}

TEST(RelaxationDive, ValuesBeyondAnyBoxLeaveTheirVariablesTheirOwnDomains) {
  // x0 + x1 = 10 with goals 3 and 7; relaxed values that no box can be made of.
  SearchProblem p;
  p.vars = {withGoal(3), withGoal(7)};
  p.rows = {row({{0, 1}, {1, 1}}, 10, 10)};
  for (const double odd : {static_cast<double>(NAN), static_cast<double>(INFINITY), 1e300}) {
    const auto point = relaxationDive(p, {odd, 7.0}, INFINITY, SearchLimits{});
    ASSERT_TRUE(point.has_value());
    EXPECT_TRUE(satisfies(p, *point));
  }
}

TEST(RelaxationDive, ALargeAssemblyFactorisedByCholmodHasAnIntegerPointNearItsRelaxation) {
  // 250 blocks in 8 layers, 6,936 classes after presolve: past the size where CHOLMOD
  // factorises in place of Eigen's simplicial LDL^T (relaxation_point.cpp). The relaxed point
  // keeps the rows to within its tolerance and the integer point near it keeps them exactly.
  const Problem problem = bench::assemblyProblem(250, 8, 18);
  const Presolved pre = presolve(problem);
  ASSERT_FALSE(pre.infeasible);
  ASSERT_GE(pre.problem.vars.size(), 4000u);
  RelaxationPoint relaxation(pre.problem);
  ASSERT_TRUE(relaxation.ready());
  const std::vector<double> x = relaxation.solve(INFINITY, SearchLimits{});
  ASSERT_EQ(x.size(), pre.problem.vars.size());
  double worst = 0;
  for (const SearchRow& r : pre.problem.rows) {
    double sum = 0;
    for (const auto& [k, a] : r.terms) sum += static_cast<double>(a) * x[static_cast<size_t>(k)];
    if (r.lo > -kOpenRow) worst = std::max(worst, static_cast<double>(r.lo) - sum);
    if (r.hi < kOpenRow) worst = std::max(worst, sum - static_cast<double>(r.hi));
  }
  EXPECT_LT(worst, 0.1);
  std::cout << pre.problem.vars.size() << " classes: rows kept to within " << worst << "\n";
  const auto point = relaxationDive(pre.problem, x, INFINITY, SearchLimits{});
  ASSERT_TRUE(point.has_value());
  EXPECT_TRUE(satisfies(pre.problem, *point));
}
