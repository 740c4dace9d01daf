// Surface interval constraints (paper, "Surface Interval Constraints"): vertex types, schemes,
// i-j labels and the exact rows of each scheme, hand-derived from the geometry of each surface.
// Curves are named by their midpoints, so the expectations say which edge is which.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "test_solids.h"

using namespace iastudio;
using iastudio::test::curveAt;
using iastudio::test::surfaceAt;

namespace {

/// A row in canonical form: terms sorted, equality rows signed so the first coefficient is > 0.
struct Row {
  std::vector<std::pair<Id, long>> terms;
  RowSense sense;
  long rhs;
  bool operator<(const Row& o) const {
    return std::tie(terms, sense, rhs) < std::tie(o.terms, o.sense, o.rhs);
  }
  bool operator==(const Row& o) const { return !(*this < o) && !(o < *this); }
};

Row canonical(std::vector<std::pair<Id, long>> terms, RowSense sense, long rhs) {
  std::sort(terms.begin(), terms.end());
  if (sense == RowSense::Equal && !terms.empty() && terms.front().second < 0) {
    for (auto& t : terms) t.second = -t.second;
    rhs = -rhs;
  }
  return {terms, sense, rhs};
}

Row eq(std::vector<std::pair<Id, long>> terms) {
  return canonical(std::move(terms), RowSense::Equal, 0);
}
/// a + b + ... = c + d + ...
Row sums(std::vector<Id> left, std::vector<Id> right) {
  std::vector<std::pair<Id, long>> terms;
  for (Id c : left) terms.push_back({c, 1});
  for (Id c : right) terms.push_back({c, -1});
  return eq(terms);
}
Row even(std::vector<Id> curves) {
  std::vector<std::pair<Id, long>> terms;
  for (Id c : curves) terms.push_back({c, 1});
  return canonical(terms, RowSense::Even, 0);
}
Row atLeast(std::vector<Id> curves, long m) {
  std::vector<std::pair<Id, long>> terms;
  for (Id c : curves) terms.push_back({c, 1});
  return canonical(terms, RowSense::GreaterEqual, m);
}

std::multiset<Row> rowsOf(const ConstraintSystem& system, Id surface) {
  std::multiset<Row> rows;
  for (const ConstraintRow& r : system.rows) {
    if (r.origin.entityKind != EntityKind::Surface || r.origin.entity != surface) continue;
    std::vector<std::pair<Id, long>> terms;
    for (const Term& t : r.terms) terms.push_back({t.curve, t.coefficient});
    rows.insert(canonical(terms, r.sense, r.rhs));
  }
  return rows;
}

ConstraintSystem build(const Model& model, const Settings& settings = {}) {
  return buildConstraintSystem(model, settings);
}

}  // namespace

TEST(VertexTypes, BandsFollowTheInteriorAngle) {
  auto type = [](double degrees) { return classifyInteriorAngle(degrees * M_PI / 180); };
  EXPECT_EQ(type(0), VertexType::End);
  EXPECT_EQ(type(44), VertexType::End);
  EXPECT_EQ(type(46), VertexType::Corner);
  EXPECT_EQ(type(90), VertexType::Corner);
  EXPECT_EQ(type(134), VertexType::Corner);
  EXPECT_EQ(type(180), VertexType::Side);
  EXPECT_EQ(type(224), VertexType::Side);
  EXPECT_EQ(type(270), VertexType::Reversal);
  EXPECT_EQ(quarterTurns(VertexType::End), 2);
  EXPECT_EQ(quarterTurns(VertexType::Reversal), -1);
}

TEST(SurfaceConstraints, RectangleIsMappedWithOppositeSidesEqual) {
  const Model m = buildExample("through-hole-block");
  const Id front = surfaceAt(m, {2, 0, 1});  // the side face at y = 0
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[front - 1];
  EXPECT_EQ(a.scheme, Scheme::Map);
  EXPECT_EQ(a.corners, 4);
  const Id bottom = curveAt(m, {2, 0, 0}), top = curveAt(m, {2, 0, 2});
  const Id left = curveAt(m, {0, 0, 1}), right = curveAt(m, {4, 0, 1});
  EXPECT_EQ(rowsOf(s, front), (std::multiset<Row>{sums({bottom}, {top}), sums({left}, {right})}));
  // Labels: opposite uses carry opposite labels of the same axis.
  const Loop& loop = m.loop(a.loops[0].loop);
  std::map<Id, Label> label;
  for (size_t k = 0; k < loop.uses.size(); ++k) label[loop.uses[k].curve] = a.loops[0].labels[k];
  EXPECT_EQ(label[bottom], rotated(label[top], 2));
  EXPECT_EQ(label[left], rotated(label[right], 2));
  EXPECT_NE(isI(label[bottom]), isI(label[left]));
}

TEST(SurfaceConstraints, LShapedCapIsSubmappedWithSumsOfSteps) {
  const Model m = buildExample("l-block");
  // The L is a 4 x 1.5 bar (centroid (2, 0.75)) and a 1.5 x 2.5 bar (centroid (0.75, 2.75)).
  const Id cap = surfaceAt(m, {(6 * 2 + 3.75 * 0.75) / 9.75, (6 * 0.75 + 3.75 * 2.75) / 9.75, 2});
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[cap - 1];
  EXPECT_EQ(a.scheme, Scheme::Submap);
  EXPECT_EQ(a.corners, 5);
  EXPECT_EQ(a.reversals, 1);
  // L: (0,0) (4,0) (4,1.5) (1.5,1.5) (1.5,4) (0,4) at z = 2.
  const Id b = curveAt(m, {2, 0, 2}), r = curveAt(m, {4, 0.75, 2}),
           stepTop = curveAt(m, {2.75, 1.5, 2});
  const Id stepSide = curveAt(m, {1.5, 2.75, 2}), top = curveAt(m, {0.75, 4, 2}),
           l = curveAt(m, {0, 2, 2});
  EXPECT_EQ(rowsOf(s, cap),
            (std::multiset<Row>{sums({b}, {stepTop, top}), sums({l}, {r, stepSide})}));
}

TEST(SurfaceConstraints, SurfaceWithAHoleHasRowsPerLoop) {
  const Model m = test::extrudedProfile({{0, 0}, {4, 0}, {4, 4}, {0, 4}},
                                        {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}, 1);
  const Id cap = surfaceAt(m, {2, 2, 1});
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[cap - 1];
  EXPECT_EQ(a.scheme, Scheme::Submap);
  ASSERT_EQ(a.loops.size(), 2u);
  EXPECT_EQ(a.loops[0].turns, 4);
  EXPECT_EQ(a.loops[1].turns, -4);  // four reversals around the hole
  auto at = [&](double x, double y) { return curveAt(m, {x, y, 1}); };
  EXPECT_EQ(rowsOf(s, cap),
            (std::multiset<Row>{sums({at(2, 0)}, {at(2, 4)}), sums({at(0, 2)}, {at(4, 2)}),
                                sums({at(2, 1)}, {at(2, 3)}), sums({at(1, 2)}, {at(3, 2)})}));
  // The hole's labels agree with the outer loop's directions on a planar surface.
  const Loop& outer = m.loop(a.loops[0].loop);
  const Loop& hole = m.loop(a.loops[1].loop);
  std::map<Id, Label> label;
  for (size_t k = 0; k < outer.uses.size(); ++k) label[outer.uses[k].curve] = a.loops[0].labels[k];
  for (size_t k = 0; k < hole.uses.size(); ++k) label[hole.uses[k].curve] = a.loops[1].labels[k];
  EXPECT_EQ(isI(label[at(2, 0)]), isI(label[at(2, 1)]));
  // The outer bottom is walked towards +x, the hole's bottom (clockwise) towards -x.
  EXPECT_EQ(label[at(2, 1)], rotated(label[at(2, 0)], 2));
  for (const ConstraintRow& r : s.rows) {
    if (r.origin.entity == cap && r.text.find("inner loop") != std::string::npos) {
      EXPECT_NE(r.text.find("(submap, "), std::string::npos) << r.text;
    }
  }
}

TEST(SurfaceConstraints, CylinderSideWithASeamKeepsOnlyTheRingRow) {
  const Model m = buildExample("through-hole-block");
  Id wall = 0;
  for (const Surface& f : m.surfaces())
    if (f.geometry == "cylinder") wall = f.id;
  const ConstraintSystem s = build(m);
  EXPECT_EQ(s.surfaces[wall - 1].scheme, Scheme::Map);
  // The seam is walked once each way: its j row cancels and is dropped.
  const Id bottom = curveAt(m, {2 - 0.75, 1.5, 0}), top = curveAt(m, {2 - 0.75, 1.5, 2});
  EXPECT_EQ(rowsOf(s, wall), (std::multiset<Row>{sums({bottom}, {top})}));
}

TEST(SurfaceConstraints, PavedCapHasAnEvenBoundaryOfAtLeastFour) {
  const Model m = buildExample("through-hole-block");
  Id top = 0;
  for (const Surface& f : m.surfaces())
    if (f.planar && f.planeNormal.z > 0.5) top = f.id;
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[top - 1];
  EXPECT_EQ(a.scheme, Scheme::Pave);
  EXPECT_NE(a.reason.find("inner loop"), std::string::npos) << a.reason;
  const std::vector<Id> boundary = {curveAt(m, {2, 0, 2}), curveAt(m, {4, 1.5, 2}),
                                    curveAt(m, {2, 3, 2}), curveAt(m, {0, 1.5, 2}),
                                    curveAt(m, {2 - 0.75, 1.5, 2})};
  EXPECT_EQ(rowsOf(s, top), (std::multiset<Row>{even(boundary), atLeast(boundary, 4)}));
}

TEST(SurfaceConstraints, ThroughHoleBlockHasThirteenRows) {
  const Model m = buildExample("through-hole-block");
  const ConstraintSystem s = build(m);
  // 4 mapped sides x 2 + hole wall 1 + 2 paved caps x 2.
  EXPECT_EQ(s.rows.size(), 13u);
  int mapped = 0, paved = 0;
  for (const SurfaceAnalysis& a : s.surfaces) {
    mapped += a.scheme == Scheme::Map;
    paved += a.scheme == Scheme::Pave;
  }
  EXPECT_EQ(mapped, 5);
  EXPECT_EQ(paved, 2);
  const Id back = surfaceAt(m, {2, 3, 1});
  EXPECT_EQ(rowsOf(s, back),
            (std::multiset<Row>{sums({curveAt(m, {2, 3, 0})}, {curveAt(m, {2, 3, 2})}),
                                sums({curveAt(m, {0, 3, 1})}, {curveAt(m, {4, 3, 1})})}));
}

TEST(SurfaceConstraints, CamShaftFlanksAreMappedAndCapsPaved) {
  const Model m = buildExample("cam-shaft");
  const ConstraintSystem s = build(m);
  int flanks = 0;
  for (const Surface& f : m.surfaces()) {
    const SurfaceAnalysis& a = s.surfaces[f.id - 1];
    if (f.planar && std::abs(f.planeNormal.z) > 0.5) {
      // Caps: the cam profile joins smoothly (four Side vertices), so they are paved.
      EXPECT_EQ(a.scheme, Scheme::Pave) << "surface " << f.id;
      continue;
    }
    EXPECT_EQ(a.scheme, Scheme::Map) << "surface " << f.id;
    const Loop& loop = m.loop(f.loops[0]);
    std::vector<Id> horizontal, vertical;
    for (const CurveUse& u : loop.uses) {
      const Curve& c = m.curve(u.curve);
      (std::abs(c.startTangent.z) > 0.99 ? vertical : horizontal).push_back(c.id);
    }
    std::set<Id> verticalSet(vertical.begin(), vertical.end());
    std::multiset<Row> want = {sums({horizontal[0]}, {horizontal[1]})};
    if (verticalSet.size() == 2) want.insert(sums({vertical[0]}, {vertical[1]}));  // else a seam
    EXPECT_EQ(rowsOf(s, f.id), want) << "surface " << f.id;
    if (f.centroid.z < 1.5) ++flanks;
  }
  EXPECT_GE(flanks, 4);
  // Cam bottom: profile (4 curves) + bore circle, paved.
  Id bottom = 0;
  for (const Surface& f : m.surfaces())
    if (f.planar && f.planeNormal.z < -0.5) bottom = f.id;
  std::vector<Id> boundary;
  for (Id loopId : m.surface(bottom).loops)
    for (const CurveUse& u : m.loop(loopId).uses) boundary.push_back(u.curve);
  EXPECT_EQ(boundary.size(), 5u);
  EXPECT_EQ(rowsOf(s, bottom), (std::multiset<Row>{even(boundary), atLeast(boundary, 4)}));
}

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
    if (r.sense == RowSense::Equal && r.terms.size() == 2 &&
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

TEST(SurfaceConstraints, UShapedSurfaceOverlapIsFoundAndItsRowReturned) {
  // U: (0,0) (5,0) (5,3) (3.5,3) (3.5,1) (1.5,1) (1.5,3) (0,3).
  const Model m = test::extrudedProfile(
      {{0, 0}, {5, 0}, {5, 3}, {3.5, 3}, {3.5, 1}, {1.5, 1}, {1.5, 3}, {0, 3}}, {}, 1);
  Id top = 0;
  for (const Surface& f : m.surfaces())
    if (f.planar && f.planeNormal.z > 0.5) top = f.id;
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[top - 1];
  ASSERT_EQ(a.scheme, Scheme::Submap);
  auto at = [&](double x, double y) { return curveAt(m, {x, y, 1}); };
  const Id bottom = at(2.5, 0), rightOuter = at(5, 1.5), rightTop = at(4.25, 3),
           rightInner = at(3.5, 2);
  const Id gap = at(2.5, 1), leftInner = at(1.5, 2), leftTop = at(0.75, 3), leftOuter = at(0, 1.5);
  // Intervals satisfying both submap rows (5 = 1 + 3 + 1, 3 + 3 = 3 + 3) yet the inner bottom
  // (the gap) lies on the outer bottom: a base of zero thickness.
  std::vector<long> x(m.curves().size(), 1);
  x[bottom - 1] = 5, x[rightTop - 1] = 1, x[gap - 1] = 3, x[leftTop - 1] = 1;
  x[rightOuter - 1] = 3, x[rightInner - 1] = 3, x[leftInner - 1] = 3, x[leftOuter - 1] = 3;
  for (const ConstraintRow& r : s.rows) {
    if (r.origin.entity == top) {
      EXPECT_TRUE(r.satisfiedBy(x)) << r.text;
    }
  }
  const auto row = findSubmapOverlap(m, a, x);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->origin.kind, "submap-overlap");
  EXPECT_FALSE(row->satisfiedBy(x));
  // The base must keep at least one layer: an arm's outer side exceeds its inner side.
  const Row got = canonical({{row->terms[0].curve, row->terms[0].coefficient},
                             {row->terms[1].curve, row->terms[1].coefficient}},
                            row->sense, row->rhs);
  EXPECT_TRUE(got == canonical({{rightOuter, 1}, {rightInner, -1}}, RowSense::GreaterEqual, 1) ||
              got == canonical({{leftOuter, 1}, {leftInner, -1}}, RowSense::GreaterEqual, 1))
      << row->text;
  // With a real base the surface does not overlap.
  x[rightOuter - 1] = 4, x[leftOuter - 1] = 4;
  EXPECT_FALSE(findSubmapOverlap(m, a, x).has_value());
}

TEST(SurfaceConstraints, VertexTypeOverrideChangesTheScheme) {
  const Model m = buildExample("through-hole-block");
  const Id front = surfaceAt(m, {2, 0, 1});
  const Loop& loop = m.loop(m.surface(front).loops[0]);
  Settings settings;
  settings.surfaces[front].vertexTypes[loop.vertices[0]] = VertexType::Side;
  const ConstraintSystem s = build(m, settings);
  EXPECT_EQ(s.surfaces[front - 1].scheme, Scheme::TriPrimitive);
  EXPECT_EQ(s.surfaces[front - 1].corners, 3);
  // Triprimitive: even, >= 6, three side rows.
  int sideRows = 0;
  for (const ConstraintRow& r : s.rows)
    if (r.origin.entity == front && r.origin.kind == "tri-side") ++sideRows;
  EXPECT_EQ(sideRows, 3);
}

TEST(SurfaceConstraints, LoopMinimumAndUserConstraintsAddRows) {
  const Model m = buildExample("l-block");
  Settings settings;
  settings.surfaces[1].loopMin = 10;
  settings.constraints = {"c2 + c3 >= c4 + c5 + 4", "2*curve 7 = curve 9 - 1"};
  const ConstraintSystem s = build(m, settings);
  const ConstraintRow& user1 = s.rows[s.rows.size() - 2];
  EXPECT_EQ(user1.origin.kind, "user");
  EXPECT_EQ(user1.text, "user constraint 1: curve 2 + curve 3 >= curve 4 + curve 5 + 4");
  EXPECT_EQ(user1.sense, RowSense::GreaterEqual);
  EXPECT_EQ(user1.rhs, 4);
  const ConstraintRow& user2 = s.rows.back();
  EXPECT_EQ(user2.text, "user constraint 2: 2 curve 7 + 1 = curve 9");
  bool loopMin = false;
  for (const ConstraintRow& r : s.rows)
    if (r.origin.kind == "loop-min" && r.origin.entity == 1)
      loopMin = r.rhs == 10 && r.terms.size() == 4;
  EXPECT_TRUE(loopMin);
}

TEST(SurfaceConstraints, GoalsFollowSizePrecedenceAndFirmness) {
  const Model m = buildExample("through-hole-block");
  const Id c = curveAt(m, {2, 0, 0});  // length 4, on the front side and the bottom
  Settings settings;
  settings.size = 0.5;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c - 1].goal, 8);
  settings.volumes[1].size = 1;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c - 1].goal, 4);
  settings.surfaces[surfaceAt(m, {2, 0, 1})].size = 0.25;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c - 1].goal, 16);
  settings.curves[c].size = 2;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c - 1].goal, 2);
  settings.curves[c].intervals = 7;
  CurveGoal g = curveGoals(m, settings)[c - 1];
  EXPECT_EQ(g.firmness, Firmness::Soft);
  EXPECT_DOUBLE_EQ(g.goal, 7);
  settings.curves[c].firmness = Firmness::Hard;
  g = curveGoals(m, settings)[c - 1];
  EXPECT_EQ(g.lo, 7);
  EXPECT_EQ(g.hi, 7);
  // A curve shorter than its size still aims at one interval.
  settings.curves[c] = {};
  settings.curves[c].size = 100;
  EXPECT_DOUBLE_EQ(curveGoals(m, settings)[c - 1].goal, 1);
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
  EXPECT_EQ(test::buildFailure(m, s),
            "surface " + std::to_string(top) + ": 2 loops, cannot map (map needs one loop)");
  s = {};
  s.surfaces[top].scheme = Scheme::Submap;
  EXPECT_NE(test::buildFailure(m, s).find("inner loop"), std::string::npos);
  EXPECT_NE(test::buildFailure(m, s).find("turns sum to 0 degrees, not -360: cannot submap"),
            std::string::npos);
  s = {};
  s.surfaces[wall].scheme = Scheme::TriPrimitive;
  EXPECT_EQ(test::buildFailure(m, s),
            "surface " + std::to_string(wall) +
                ": 4 corners, triprimitive needs three corners and sides only");
  s = {};
  s.size = std::nan("");
  EXPECT_EQ(test::buildFailure(m, s), "default size: size must be a positive number (got nan)");
  s = {};
  s.surfaces[3].size = 0;
  EXPECT_EQ(test::buildFailure(m, s), "surface 3: size must be a positive number (got 0)");
  s = {};
  s.curves[5].size = -2;
  EXPECT_EQ(test::buildFailure(m, s), "curve 5: size must be a positive number (got -2)");
  s = {};
  s.curves[7].lo = 5;
  s.curves[7].hi = 3;
  EXPECT_EQ(test::buildFailure(m, s), "curve 7: lower bound 5 exceeds upper bound 3");
  s = {};
  s.curves[7].intervals = 2;
  s.curves[7].firmness = Firmness::Hard;
  s.curves[7].lo = 3;
  EXPECT_EQ(test::buildFailure(m, s), "curve 7: fixed at 2, outside its bounds [3, inf]");
  s = {};
  s.constraints = {"c2 + c99 = 4"};
  EXPECT_EQ(test::buildFailure(m, s),
            "user constraint 1 'c2 + c99 = 4': curve 99 does not exist (the model "
            "has 15 curves) at position 6");
  s = {};
  s.constraints = {"c2 + c3 >> 4"};
  EXPECT_NE(test::buildFailure(m, s).find("expected =, <= or >="), std::string::npos);
  s = {};
  s.curves[40].intervals = 3;
  EXPECT_EQ(test::buildFailure(m, s), "curve 40 does not exist (the model has 15 curves)");
}

TEST(Settings, JsonRoundTripAndFieldErrors) {
  const std::string text = R"({"format": "iastudio-settings/1", "size": 0.5,
    "volumes": {"1": {"size": 0.4}},
    "surfaces": {"4": {"size": 0.3, "scheme": "pave", "loop_min": 4, "vertex_types": {"7": "corner"}}},
    "curves": {"3": {"intervals": 8, "firmness": "hard", "lo": 2, "hi": 20}},
    "constraints": ["c2 + c3 >= c4 + c5 + 4"]})";
  const Settings s = parseSettingsJson(text, "a.json");
  EXPECT_EQ(*s.size, 0.5);
  EXPECT_EQ(*s.surfaces.at(4).scheme, Scheme::Pave);
  EXPECT_EQ(s.surfaces.at(4).vertexTypes.at(7), VertexType::Corner);
  EXPECT_EQ(*s.curves.at(3).firmness, Firmness::Hard);
  EXPECT_EQ(*s.curves.at(3).hi, 20);
  const Settings again = parseSettingsJson(settingsToJson(s), "b.json");
  EXPECT_EQ(settingsToJson(again), settingsToJson(s));
  auto error = [](const std::string& doc) {
    try {
      (void)parseSettingsJson(doc, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(R"({"curves": {"3": {"lo": 2.5}}})"),
            "s.json: curves.3.lo: expected a whole number, got 2.5");
  EXPECT_EQ(error(R"({"surfaces": {"x": {}}})"),
            "s.json: surfaces.x: 'x' is not an id (1, 2, ...)");
  EXPECT_EQ(
      error(R"({"surfaces": {"2": {"scheme": "hexagon"}}})"),
      "s.json: surfaces.2.scheme: unknown scheme 'hexagon' (map, submap, pave, triprimitive)");
  EXPECT_EQ(error(R"({"sizes": 3})"), "s.json: document.sizes: unknown field");
  EXPECT_NE(error("{not json").find("s.json: not valid JSON"), std::string::npos);
}
