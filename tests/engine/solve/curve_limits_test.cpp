// What holds a curve away from its goal (iastudio/curve_limits.h): on optimal answers every
// better move of a curve alone is blocked, and what is listed is exactly what the move breaks.

#include "iastudio/curve_limits.h"

#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "iastudio/examples.h"
#include "iastudio/model_problem.h"
#include "iastudio/ratio.h"
#include "iastudio/solver.h"

using namespace iastudio;

namespace {

ConstraintSystem intendedSystem(const Model& m, Settings settings = {}) {
  for (const SweepSpec& d : intendedSweeps(m)) settings.sweeps[d.volume] = d;
  return buildConstraintSystem(m, settings);
}

}  // namespace

TEST(CurveLimits, OnOptimalAnswersEveryBetterMoveIsBlockedByExactlyWhatItBreaks) {
  // Each example with its own goals, and again with seeded random goals (most curves then sit
  // away from their best count).
  int away = 0, checkedRows = 0;
  std::mt19937 rng(31);
  for (const char* name : {"through-hole-block", "blind-hole-block", "cam-shaft", "plate-holes-16",
                           "fig10-target-hole", "fig11-b", "l-block", "bolted-plates"})
    for (const bool randomGoals : {false, true}) {
      SCOPED_TRACE(std::string(name) + (randomGoals ? ", random goals" : ""));
      const Model m = buildExample(name);
      Settings settings;
      if (randomGoals)
        for (const Curve& c : m.curves())
          settings.curves[c.id].intervals = std::uniform_real_distribution<double>(1, 12)(rng);
      const ConstraintSystem system = intendedSystem(m, settings);
      const SolveResult r = solveProblem(problemFromSystem(m, system));
      ASSERT_EQ(r.status, SolveStatus::Optimal);
      for (const CurveGoal& g : system.curves) {
        const CurveLimits l = curveLimits(system, r.x, g.curve);
        EXPECT_EQ(l.assigned, intervalOf(r.x, g.curve));
        if (l.direction == 0) {
          EXPECT_TRUE(l.limits.empty());
          for (const int d : {-1, 1})
            EXPECT_GE(compareRatios(goalRatio(g.goal, l.assigned + d), l.ratio), 0);
          continue;
        }
        ++away;
        // The one-step move is blocked (else the answer was not optimal).
        bool oneStep = false;
        for (const CurveLimit& c : l.limits) oneStep = oneStep || c.step == l.direction;
        EXPECT_TRUE(oneStep) << l.text(system);
        // Each row containing the curve is listed exactly when the move breaks it.
        for (const int step : {1, 2}) {
          const long delta = step * l.direction;
          std::vector<long> moved = r.x;
          moved[static_cast<size_t>(g.curve - 1)] += delta;
          for (const ConstraintRow& row : system.rows) {
            bool holds = false;
            for (const Term& t : row.terms) holds = holds || t.curve == g.curve;
            if (!holds) continue;
            bool listed = false;
            for (const CurveLimit& c : l.limits)
              listed = listed || (c.row == row.id && c.step == delta);
            const bool improving =
                compareRatios(goalRatio(g.goal, l.assigned + delta), l.ratio) < 0;
            if (improving) {
              EXPECT_EQ(listed, !row.satisfiedBy(moved)) << row.text;
              ++checkedRows;
            } else {
              EXPECT_FALSE(listed);
            }
          }
        }
      }
    }
  EXPECT_GT(away, 150);
  EXPECT_GT(checkedRows, 300);
  std::cout << away << " curves away from their best count, " << checkedRows
            << " rows checked against the move\n";
}

TEST(CurveLimits, AnUpperBoundUnderTheGoalIsNamedAndTheTextShowsTheRows) {
  const Model m = buildExample("cam-shaft");
  ConstraintSystem plain = intendedSystem(m);
  // The curve with the largest goal, bounded to half of it.
  Id curve = 1;
  for (const CurveGoal& g : plain.curves)
    if (g.goal > plain.curves[curve].goal) curve = g.curve;
  const long bound = static_cast<long>(plain.curves[curve].goal / 2);
  ASSERT_GE(bound, 1);
  Settings settings;
  settings.curves[curve].hi = bound;
  const ConstraintSystem system = intendedSystem(m, settings);
  const SolveResult r = solveProblem(problemFromSystem(m, system));
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  const CurveLimits l = curveLimits(system, r.x, curve);
  EXPECT_EQ(l.assigned, bound);
  EXPECT_EQ(l.direction, 1);
  bool named = false;
  for (const CurveLimit& c : l.limits)
    named = named || (c.row == 0 && c.why == "upper bound " + std::to_string(bound));
  EXPECT_TRUE(named) << l.text(system);
  const std::string text = l.text(system);
  EXPECT_NE(text.find("more would be better"), std::string::npos) << text;
  EXPECT_NE(text.find(std::to_string(bound + 1) + " intervals would break"), std::string::npos)
      << text;
  EXPECT_THROW((void)curveLimits(system, r.x, 0), Error);
  EXPECT_THROW((void)curveLimits(system, {1, 2}, curve), Error);
}
