// The paper's dynamic submap non-overlap rows (submap_overlap.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_problem.h"
#include "support/row_sets.h"
#include "support/test_solids.h"

using namespace iastudio;
using namespace iastudio::test;

TEST(SurfaceConstraints, UShapedSurfaceOverlapIsFoundAndItsRowReturned) {
  // U: (0,0) (5,0) (5,3) (3.5,3) (3.5,1) (1.5,1) (1.5,3) (0,3).
  const Model m = extrudedProfile(
      {{0, 0}, {5, 0}, {5, 3}, {3.5, 3}, {3.5, 1}, {1.5, 1}, {1.5, 3}, {0, 3}}, {}, 1);
  Id top = 0;
  for (const Surface& f : m.surfaces())
    if (f.planar && f.planeNormal.z > 0.5) top = f.id;
  const ConstraintSystem s = build(m);
  const SurfaceAnalysis& a = s.surfaces[top];
  ASSERT_EQ(a.scheme, Scheme::Submap);
  auto at = [&](double x, double y) { return curveAt(m, {x, y, 1}); };
  const Id bottom = at(2.5, 0), rightOuter = at(5, 1.5), rightTop = at(4.25, 3),
           rightInner = at(3.5, 2);
  const Id gap = at(2.5, 1), leftInner = at(1.5, 2), leftTop = at(0.75, 3), leftOuter = at(0, 1.5);
  // Intervals satisfying both submap rows (5 = 1 + 3 + 1, 3 + 3 = 3 + 3) yet the inner bottom
  // (the gap) lies on the outer bottom: a base of zero thickness.
  std::vector<long> x(m.curves().size(), 1);
  x[static_cast<size_t>(columnOf(bottom))] = 5, x[static_cast<size_t>(columnOf(rightTop))] = 1,
  x[static_cast<size_t>(columnOf(gap))] = 3, x[static_cast<size_t>(columnOf(leftTop))] = 1;
  x[static_cast<size_t>(columnOf(rightOuter))] = 3,
  x[static_cast<size_t>(columnOf(rightInner))] = 3, x[static_cast<size_t>(columnOf(leftInner))] = 3,
  x[static_cast<size_t>(columnOf(leftOuter))] = 3;
  for (const ConstraintRow& r : s.rows) {
    if (r.origin.entity == top) {
      EXPECT_TRUE(r.satisfiedBy(x)) << r.text;
    }
  }
  const auto row = findSubmapOverlap(m, a, x);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->origin.kind, RowKind::SubmapOverlap);
  EXPECT_FALSE(row->satisfiedBy(x));
  // The base must keep at least one layer: an arm's outer side exceeds its inner side.
  const Row got = canonical({{row->terms[0].curve, row->terms[0].coefficient},
                             {row->terms[1].curve, row->terms[1].coefficient}},
                            row->sense, row->rhs);
  EXPECT_TRUE(got == canonical({{rightOuter, 1}, {rightInner, -1}}, Sense::GreaterEqual, 1) ||
              got == canonical({{leftOuter, 1}, {leftInner, -1}}, Sense::GreaterEqual, 1))
      << row->text;
  // With a real base the surface does not overlap.
  x[static_cast<size_t>(columnOf(rightOuter))] = 4, x[static_cast<size_t>(columnOf(leftOuter))] = 4;
  EXPECT_FALSE(findSubmapOverlap(m, a, x).has_value());
}
