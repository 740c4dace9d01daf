// Surface interval constraints (paper, "Surface Interval Constraints"): schemes, i-j labels and
// the exact rows of each scheme, hand-derived from the geometry of each surface. Curves are named
// by their midpoints, so the expectations say which edge is which.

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

TEST(SurfaceConstraints, RectangleIsMappedWithOppositeSidesEqual) {
  const Model m = buildExample("through-hole-block");
  const Id front = surfaceAt(m, {2, 0, 1});  // the side face at y = 0
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[front];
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
  const SurfaceAnalysis& a = s.surfaces[cap];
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
  const Model m =
      extrudedProfile({{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}, 1);
  const Id cap = surfaceAt(m, {2, 2, 1});
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[cap];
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
  EXPECT_EQ(s.surfaces[wall].scheme, Scheme::Map);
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
  const SurfaceAnalysis& a = s.surfaces[top];
  EXPECT_EQ(a.scheme, Scheme::Pave);
  EXPECT_NE(a.reason.find("inner loop"), std::string::npos) << a.reason;
  const std::vector<Id> boundary = {curveAt(m, {2, 0, 2}), curveAt(m, {4, 1.5, 2}),
                                    curveAt(m, {2, 3, 2}), curveAt(m, {0, 1.5, 2}),
                                    curveAt(m, {2 - 0.75, 1.5, 2})};
  EXPECT_EQ(rowsOf(s, top), (std::multiset<Row>{even(boundary)}));
}

TEST(SurfaceConstraints, ThroughHoleBlockHasElevenRows) {
  const Model m = buildExample("through-hole-block");
  const ConstraintSystem s = build(m);
  // 4 mapped sides x 2 + hole wall 1 + 2 paved caps x 1 (even and at least 4).
  EXPECT_EQ(s.rows.size(), 11u);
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
    const SurfaceAnalysis& a = s.surfaces[f.id];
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
  EXPECT_EQ(rowsOf(s, bottom), (std::multiset<Row>{even(boundary)}));
}

TEST(SurfaceConstraints, VertexTypeOverrideChangesTheScheme) {
  const Model m = buildExample("through-hole-block");
  const Id front = surfaceAt(m, {2, 0, 1});
  const Loop& loop = m.loop(m.surface(front).loops[0]);
  Settings settings;
  settings.surfaces[front].vertexTypes[loop.vertices[0]] = VertexType::Side;
  const ConstraintSystem s = build(m, settings);
  EXPECT_EQ(s.surfaces[front].scheme, Scheme::TriPrimitive);
  EXPECT_EQ(s.surfaces[front].corners, 3);
  // Triprimitive: even and at least 6 (one Even row over rhs 2), three side rows.
  int sideRows = 0, evenRows = 0;
  for (const ConstraintRow& r : s.rows) {
    if (r.origin.entity != front) continue;
    sideRows += r.origin.kind == RowKind::TriSide;
    evenRows += r.origin.kind == RowKind::TriEven && r.sense == Sense::Even && r.rhs == 2;
  }
  EXPECT_EQ(sideRows, 3);
  EXPECT_EQ(evenRows, 1);
}
