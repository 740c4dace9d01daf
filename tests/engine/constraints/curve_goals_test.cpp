// Goals from sizes and counts, with Cubit's precedence (curve_goals.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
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
