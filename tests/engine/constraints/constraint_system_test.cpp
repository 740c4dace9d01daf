// A model's whole system: surface rows tying curves (the paper's Figure 6), user rows and loop
// minimums, refused settings, and the reduction tracing contradictory fixed counts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "iastudio/constraint_json.h"
#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_solve.h"
#include "support/row_sets.h"
#include "support/test_solids.h"

using namespace iastudio;
using namespace iastudio::test;

// The paper's Figure 6 / eq. 5 on our blind-hole-block: the equalities of two curves that the
// surface constraints create, as classes of curves tied together.
TEST(SurfaceConstraints, BlindHoleBlockTiesCurvesAsInFigure6) {
  const Model m = buildExample("blind-hole-block");
  const ConstraintSystem s = build(m);
  std::vector<Id> parent(m.curves().size() + 1);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<Id(Id)> find = [&](Id x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  for (const ConstraintRow& r : s.rows)
    if (r.sense == Sense::Equal && r.terms.size() == 2 &&
        r.terms[0].coefficient == -r.terms[1].coefficient)
      parent[find(r.terms[0].curve)] = find(r.terms[1].curve);
  std::map<Id, std::set<Id>> classes;
  for (const Curve& c : m.curves()) classes[find(c.id)].insert(c.id);
  auto classOf = [&](Vec3 p) { return classes[find(curveAt(m, p))]; };
  auto set = [&](std::vector<Vec3> points) {
    std::set<Id> ids;
    for (Vec3 p : points) ids.insert(curveAt(m, p));
    return ids;
  };
  // Paper: I13 = I14 = I18 = I20 (the upper outer verticals).
  EXPECT_EQ(classOf({0, 0, 2.25}), set({{0, 0, 2.25}, {4, 0, 2.25}, {4, 4, 2.25}, {0, 4, 2.25}}));
  // Paper: I1 = I2 = I7 = I10 (the lower outer verticals).
  EXPECT_EQ(classOf({0, 0, 0.75}), set({{0, 0, 0.75}, {4, 0, 0.75}, {4, 4, 0.75}, {0, 4, 0.75}}));
  // Paper: I26 = I27 (the two vertical curves of the hole wall).
  EXPECT_EQ(classOf({2.8, 2, 2.25}), set({{2.8, 2, 2.25}, {1.2, 2, 2.25}}));
  // Paper: I15 = I16, I3 = I4, ... (horizontal edges of each wall). Here the upper and lower
  // walls share their middle edge and the mapped bottom ties opposite sides, so the pairs join
  // into one class per direction.
  EXPECT_EQ(classOf({2, 0, 3}),
            set({{2, 0, 3}, {2, 0, 1.5}, {2, 0, 0}, {2, 4, 3}, {2, 4, 1.5}, {2, 4, 0}}));
  EXPECT_EQ(classOf({0, 2, 3}),
            set({{0, 2, 3}, {0, 2, 1.5}, {0, 2, 0}, {4, 2, 3}, {4, 2, 1.5}, {4, 2, 0}}));
  // Each half of the hole: its top arc equals its bottom arc.
  EXPECT_EQ(classOf({2, 2.8, 3}), set({{2, 2.8, 3}, {2, 2.8, 1.5}}));
  // Nothing couples the hole's depth (I26) to the outer walls: that is the volume row's job.
  EXPECT_NE(find(curveAt(m, {2.8, 2, 2.25})), find(curveAt(m, {0, 0, 2.25})));
}

TEST(SurfaceConstraints, LoopMinimumAndUserConstraintsAddRows) {
  const Model m = buildExample("l-block");
  Settings settings;
  settings.surfaces[1].loopMin = 10;
  settings.constraints = {"c2 + c3 >= c4 + c5 + 4", "2*curve 7 = curve 9 - 1"};
  const ConstraintSystem s = build(m, settings);
  const ConstraintRow& user1 = s.rows[s.rows.size() - 2];
  EXPECT_EQ(user1.origin.kind, RowKind::User);
  EXPECT_EQ(user1.text, "user constraint 1: curve 2 + curve 3 >= curve 4 + curve 5 + 4");
  EXPECT_EQ(user1.sense, Sense::GreaterEqual);
  EXPECT_EQ(user1.rhs, 4);
  const ConstraintRow& user2 = s.rows.back();
  EXPECT_EQ(user2.text, "user constraint 2: 2 curve 7 + 1 = curve 9");
  bool loopMin = false;
  for (const ConstraintRow& r : s.rows)
    if (r.origin.kind == RowKind::LoopMin && r.origin.entity == 1)
      loopMin = r.rhs == 10 && r.terms.size() == 4;
  EXPECT_TRUE(loopMin);
}

TEST(SurfaceConstraints, BadSettingsAreRefusedNamingTheEntity) {
  const Model m = buildExample("through-hole-block");
  Id top = 0, wall = 0;
  for (const Surface& f : m.surfaces()) {
    if (f.planar && f.planeNormal.z > 0.5) top = f.id;
    if (f.geometry == "cylinder") wall = f.id;
  }
  Settings s;
  s.surfaces[top].scheme = Scheme::Map;
  EXPECT_EQ(buildFailure(m, s),
            "surface " + std::to_string(top) + ": 2 loops, cannot map (map needs one loop)");
  s = {};
  s.surfaces[top].scheme = Scheme::Submap;
  EXPECT_NE(buildFailure(m, s).find("inner loop"), std::string::npos);
  EXPECT_NE(buildFailure(m, s).find("turns sum to 0 degrees, not -360: cannot submap"),
            std::string::npos);
  s = {};
  s.surfaces[wall].scheme = Scheme::TriPrimitive;
  EXPECT_EQ(buildFailure(m, s), "surface " + std::to_string(wall) +
                                    ": 4 corners, triprimitive needs three corners and sides only");
  s = {};
  s.size = std::nan("");
  EXPECT_EQ(buildFailure(m, s), "default size: size must be a positive number (got nan)");
  s = {};
  s.surfaces[3].size = 0;
  EXPECT_EQ(buildFailure(m, s), "surface 3: size must be a positive number (got 0)");
  s = {};
  s.curves[5].size = -2;
  EXPECT_EQ(buildFailure(m, s), "curve 5: size must be a positive number (got -2)");
  s = {};
  s.curves[7].lo = 5;
  s.curves[7].hi = 3;
  EXPECT_EQ(buildFailure(m, s), "curve 7: lower bound 5 exceeds upper bound 3");
  s = {};
  s.curves[7].intervals = 2;
  s.curves[7].firmness = Firmness::Hard;
  s.curves[7].lo = 3;
  EXPECT_EQ(buildFailure(m, s), "curve 7: fixed at 2, outside its bounds [3, inf]");
  s = {};
  s.constraints = {"c2 + c99 = 4"};
  EXPECT_EQ(buildFailure(m, s),
            "user constraint 1 'c2 + c99 = 4': curve 99 does not exist (the model "
            "has 15 curves) at position 6");
  s = {};
  s.constraints = {"c2 + c3 >> 4"};
  EXPECT_NE(buildFailure(m, s).find("expected =, <= or >="), std::string::npos);
  s = {};
  s.curves[40].intervals = 3;
  EXPECT_EQ(buildFailure(m, s), "curve 40 does not exist (the model has 15 curves)");
}

// A target gets no scheme rows but its boundary must be even and at least 4, as every quad
// face's; fig11-a's two targets were left at 73 and 13 intervals when the rule was "targets are
// meshed by projection, no rows".
TEST(SurfaceConstraints, TargetsGetAnEvenBoundaryAndTheSolutionKeepsIt) {
  const Model m = buildExample("fig11-a");
  Settings settings;
  settings.sweeps[1].direction = Vec3{0, 0, -1};
  const ConstraintSystem s = build(m, settings);
  ASSERT_EQ(s.sweeps.size(), 1u);
  const std::vector<Id>& targets = s.sweeps[0].spec.targets;
  ASSERT_EQ(targets.size(), 2u);
  const ModelSolution solution = solveModel(m, s, 10);
  ASSERT_EQ(solution.result.status, SolveStatus::Optimal) << solution.result.explanation;
  for (Id target : targets) {
    std::map<Id, long> boundary;  // curve -> uses (a seam counts twice)
    for (Id loopId : m.surface(target).loops)
      for (const CurveUse& u : m.loop(loopId).uses) ++boundary[u.curve];
    int found = 0;
    for (const ConstraintRow& r : s.rows) {
      if (r.origin.entityKind != EntityKind::Surface || r.origin.entity != target) continue;
      EXPECT_EQ(r.origin.kind, RowKind::TargetEven) << r.text << ": a target has no scheme rows";
      EXPECT_EQ(r.sense, Sense::Even);
      EXPECT_EQ(r.rhs, 0);
      std::map<Id, long> terms;
      for (const Term& t : r.terms) terms[t.curve] = t.coefficient;
      EXPECT_EQ(terms, boundary) << r.text;
      EXPECT_NE(r.text.find("(target, even)"), std::string::npos) << r.text;
      ++found;
    }
    EXPECT_EQ(found, 1) << "surface " << target;
    long sum = 0;
    for (const auto& [curve, uses] : boundary)
      sum += uses * solution.result.x[static_cast<size_t>(curve - 1)];
    EXPECT_EQ(sum % 2, 0) << "surface " << target << " boundary " << sum;
    EXPECT_GE(sum, 4);
  }
}

// A goal edit makes only the goals again (what the GUI does on every size or count change): the
// result must be the whole build's, and anything that touches rows or fixed counts must be left
// to the whole build.
TEST(ConstraintSystem, AGoalEditRebuildsOnlyTheGoalsAndEqualsTheWholeBuild) {
  for (const char* name :
       {"cam-shaft", "plate-holes-9", "blind-hole-block", "through-hole-block"}) {
    SCOPED_TRACE(name);
    const Model m = buildExample(name);
    Settings base;
    for (const Volume& v : m.volumes()) {
      SweepSpec s;
      s.volume = v.id;
      s.automatic = true;
      base.sweeps[v.id] = s;
    }
    const ConstraintSystem system = buildConstraintSystem(m, base);
    const Id curve = m.curves().front().id, surface = m.surfaces().back().id;
    std::vector<Settings> goalEdits(5, base);
    goalEdits[0].size = 0.37;
    goalEdits[1].surfaces[surface].size = 0.21;
    goalEdits[2].curves[curve].intervals = 7;  // soft: a goal, not a bound
    goalEdits[3].volumes[m.volumes().front().id].size = 0.5, goalEdits[3].curves[curve].size = 1;
    goalEdits[4].curves[curve].lo = 2, goalEdits[4].curves[curve].hi = 40;  // bounds, not rows
    for (const Settings& s : goalEdits) {
      const std::optional<ConstraintSystem> quick = rebuildGoals(system, base, m, s);
      ASSERT_TRUE(quick.has_value()) << settingsToJson(s);
      const ConstraintSystem whole = buildConstraintSystem(m, s);
      EXPECT_EQ(constraintSystemToJson(m, *quick), constraintSystemToJson(m, whole));
      EXPECT_EQ(sweepsToJson(*quick), sweepsToJson(whole));
      EXPECT_EQ(quick->reduction.consistent(), whole.reduction.consistent());
      // The same structure (the GUI keeps what it drew of the sweeps and rows), unlike a build.
      EXPECT_EQ(quick->structure, system.structure);
      EXPECT_NE(whole.structure, system.structure);
    }
    std::vector<Settings> otherEdits(3, base);
    otherEdits[0].curves[curve].intervals = 7,
    otherEdits[0].curves[curve].firmness = Firmness::Hard;
    otherEdits[1].surfaces[surface].scheme = Scheme::Pave;
    otherEdits[2].constraints.push_back("c" + std::to_string(curve) + " >= 2");
    for (const Settings& s : otherEdits)
      EXPECT_FALSE(rebuildGoals(system, base, m, s).has_value()) << settingsToJson(s);
    // Invalid settings are refused as by the whole build.
    Settings bad = base;
    bad.size = -1;
    EXPECT_THROW((void)rebuildGoals(system, base, m, bad), InputError);
  }
}
