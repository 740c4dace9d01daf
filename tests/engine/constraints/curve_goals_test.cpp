// Goals from sizes and counts, with Cubit's precedence (curve_goals.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_solve.h"
#include "support/row_sets.h"
#include "support/test_solids.h"

using namespace iastudio;
using namespace iastudio::test;

TEST(SurfaceConstraints, GoalsFollowSizePrecedenceAndFirmness) {
  const Model m = buildExample("through-hole-block");
  const Id c = curveAt(m, {2, 0, 0});  // length 4, on the front side and the bottom
  Settings settings;
  settings.size = 0.5;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c].goal, 8);
  settings.volumes[1].size = 1;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c].goal, 4);
  settings.surfaces[surfaceAt(m, {2, 0, 1})].size = 0.25;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c].goal, 16);
  settings.curves[c].size = 2;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c].goal, 2);
  settings.curves[c].intervals = 7;
  CurveGoal g = curveGoals(m, settings)[c];
  EXPECT_EQ(g.firmness, Firmness::Soft);
  EXPECT_DOUBLE_EQ(g.goal, 7);
  settings.curves[c].firmness = Firmness::Hard;
  g = curveGoals(m, settings)[c];
  EXPECT_EQ(g.lo, 7);
  EXPECT_EQ(g.hi, 7);
  // A curve shorter than its size still aims at one interval.
  settings.curves[c] = {};
  settings.curves[c].size = 100;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c].goal, 1);
}

TEST(SurfaceConstraints, ClosedCurvesGetAtLeastThreeIntervalsUnlessTheUserSaysOtherwise) {
  // The through hole's rims are full circles. With a size larger than the model, every curve
  // aims at 1 interval; a circle of 1 (an edge from a node to itself) or 2 (two edges on one
  // chord) has no sound mesh, so a closed curve gets lo 3 and a goal of 3.
  const Model m = buildExample("through-hole-block");
  Settings settings;
  settings.size = 100;
  int closed = 0;
  for (const Curve& c : m.curves()) {
    const CurveGoal g = curveGoals(m, settings)[c.id];
    EXPECT_EQ(g.lo, c.closed ? 3 : 1) << c.id;
    EXPECT_DOUBLE_EQ(g.goal, c.closed ? 3 : 1) << c.id;
    closed += c.closed;
  }
  ASSERT_EQ(closed, 2);
  const Id rim = std::find_if(m.curves().begin(), m.curves().end(), [](const Curve& c) {
                   return c.closed;
                 })->id;
  // The solve keeps it: both rims at least 3 (and equal, the hole wall is mapped).
  const ConstraintSystem system = buildConstraintSystem(m, settings);
  const ModelSolution solution = solveModel(m, system);
  ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
  EXPECT_GE(intervalOf(solution.result.x, rim), 3);
  // The user's own bound, count or minimum wins.
  settings.closedCurveMinimum = 1;
  EXPECT_EQ(curveGoals(m, settings)[rim].lo, 1);
  settings.closedCurveMinimum.reset();
  settings.curves[rim].lo = 2;
  EXPECT_EQ(curveGoals(m, settings)[rim].lo, 2);
  settings.curves[rim] = {};
  settings.curves[rim].intervals = 2;
  settings.curves[rim].firmness = Firmness::Hard;
  EXPECT_EQ(curveGoals(m, settings)[rim].hi, 2);
  EXPECT_EQ(curveGoals(m, settings)[rim].lo, 2);
  // A fixed count past the largest supported is refused, naming the curve (the fuzzer found
  // 8.6e27 overflowing the conversion to long).
  settings.curves[rim].intervals = 8.555555555555556e27;
  try {
    validateSettings(m, settings);
    ADD_FAILURE() << "a fixed count of 8.6e27 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("curve " + std::to_string(rim) +
                                         ": a fixed interval count of 8.55556e+27 is beyond"),
              std::string::npos)
        << e.what();
  }
  settings.curves[rim] = {};
  // And a minimum below 1 is refused, naming the setting.
  settings.closedCurveMinimum = 0;
  try {
    validateSettings(m, settings);
    ADD_FAILURE() << "a closed curve minimum of 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("closed curve minimum must be at least 1"),
              std::string::npos)
        << e.what();
  }
}
