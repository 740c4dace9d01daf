// The lp_solve wrapper (solve/ilp.h): statuses, integrality, and the traps it guards against.

#include "solve/ilp.h"

#include <gtest/gtest.h>

using namespace iastudio;

TEST(Ilp, IntegerOptimumOfASmallProgram) {
  // max x + y (min -x - y) s.t. 2x + 2y <= 7, x, y integer in [0, 10]: optimum 3.
  IlpModel m;
  const int x = m.addColumn(0, 10, true), y = m.addColumn(0, 10, true);
  m.rows.push_back({{{x, 2}, {y, 2}}, -kUnbounded, 7});
  m.objective = {{x, -1}, {y, -1}};
  const IlpResult r = solveIlp(m, SearchLimits{});
  ASSERT_EQ(r.status, IlpStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.objective, -3);
  EXPECT_DOUBLE_EQ(r.x[0] + r.x[1], 3);
}

TEST(Ilp, ARowNamingAColumnTwiceCountsItTwice) {
  // x + y + x = 7 with x, y in [0, 10], min y: x = 3, y = 1 (lp_solve alone keeps one of the two
  // entries of x and answers x = 7, y = 0).
  IlpModel m;
  const int x = m.addColumn(0, 10, true), y = m.addColumn(0, 10, true);
  m.rows.push_back({{{x, 1}, {y, 1}, {x, 1}}, 7, 7});
  m.objective = {{y, 1}};
  const IlpResult r = solveIlp(m, SearchLimits{});
  ASSERT_EQ(r.status, IlpStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.x[0], 3);
  EXPECT_DOUBLE_EQ(r.x[1], 1);
}

TEST(Ilp, ParityWithoutAnIntegerPointIsInfeasible) {
  // 2x = 3: the relaxation has x = 1.5, no integer point.
  IlpModel m;
  const int x = m.addColumn(-5, 5, true);
  m.rows.push_back({{{x, 2}}, 3, 3});
  EXPECT_EQ(solveIlp(m, SearchLimits{}).status, IlpStatus::Infeasible);
}

TEST(Ilp, CrossedBoundsAreInfeasibleNotIgnored) {
  // lp_solve refuses set_bounds with lo > hi silently; the wrapper reports it.
  IlpModel m;
  m.addColumn(3, 2, true);
  EXPECT_EQ(solveIlp(m, SearchLimits{}).status, IlpStatus::Infeasible);
}

TEST(Ilp, ResolvingTheSameModelGivesTheSameAnswer) {
  // A fresh lp_solve model each time: a second solve must not misreport (platform notes).
  IlpModel m;
  const int x = m.addColumn(1, 100, true), y = m.addColumn(1, 100, true);
  m.rows.push_back({{{x, 1}, {y, -1}}, 0, 0});
  m.rows.push_back({{{x, 1}, {y, 1}}, 6, kUnbounded});
  m.objective = {{x, 1}};
  for (int round = 0; round < 3; ++round) {
    const IlpResult r = solveIlp(m, SearchLimits{});
    ASSERT_EQ(r.status, IlpStatus::Optimal);
    EXPECT_DOUBLE_EQ(r.x[0], 3);
  }
}
