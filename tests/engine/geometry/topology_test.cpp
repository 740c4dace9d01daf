// Topology of the paper's example solids: exact counts, id determinism, orientation of loops,
// interior angles, seams, full circles, and the geometric queries.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "iastudio/sweep.h"

using namespace iastudio;

namespace {

struct Counts {
  size_t volumes, surfaces, loops, curves, vertices;
};

// Hand-derived from each construction in examples.cpp.
const std::map<std::string, Counts> kExpected = {
    // box: 6 faces + 1 seamed cylinder; 12 box edges + 2 circles + 1 seam; 8 + 2 circle vertices;
    // loops: 6 + cylinder 1 + the hole loops on top and bottom 2.
    {"through-hole-block", {1, 7, 9, 15, 10}},
    // walls split at mid depth (8 faces), top, bottom, two half-cylinder walls, hole bottom;
    // curves: 3 squares x 4 + 2 x 4 verticals + top arcs 2 + bottom arcs 2 + hole verticals 2.
    {"blind-hole-block", {1, 13, 14, 26, 16}},
    // cam bottom, 4 flanks, cam top, cylinder side, cylinder top, bore.
    {"cam-shaft", {1, 9, 12, 18, 12}},
    // 6 plate faces + 4 hole walls; 12 + 3 x 4 curves; 8 + 2 x 4 vertices; 6 + 4 + 2 x 4 loops.
    {"plate-holes-4", {1, 10, 18, 24, 16}},
    // box faces 6 + hole wall + hole end; bottom has the hole loop.
    {"fig10-target-hole", {1, 8, 9, 15, 10}},
    {"fig11-a", {1, 10, 12, 18, 12}},
    {"fig11-b", {1, 10, 12, 18, 12}},
    {"fig11-c", {1, 10, 12, 18, 12}},
    // 6 side faces + 2 caps; 3 x 6 curves; 2 x 6 vertices.
    {"l-block", {1, 8, 8, 18, 12}},
};

/// Signed area of a loop's polygon (curve polylines in walking order) around a normal.
double signedArea(const Model& model, const Loop& loop, Vec3 normal) {
  std::vector<Vec3> points;
  for (const CurveUse& use : loop.uses) {
    auto line = model.curve(use.curve).polyline;
    if (use.sense < 0) std::reverse(line.begin(), line.end());
    points.insert(points.end(), line.begin(), line.end() - 1);
  }
  Vec3 sum{};
  for (size_t i = 0; i < points.size(); ++i)
    sum = sum + cross(points[i], points[(i + 1) % points.size()]);
  return 0.5 * dot(sum, normal);
}

int countAngles(const Model& model, double degrees) {
  int n = 0;
  for (const Loop& loop : model.loops())
    for (double a : loop.interiorAngles)
      if (std::abs(a * 180 / M_PI - degrees) < 1) ++n;
  return n;
}

}  // namespace

class ExampleTopology : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleTopology, HasTheHandDerivedCounts) {
  const Model model = buildExample(GetParam());
  const Counts& c = kExpected.at(GetParam());
  EXPECT_EQ(model.volumes().size(), c.volumes);
  EXPECT_EQ(model.surfaces().size(), c.surfaces);
  EXPECT_EQ(model.loops().size(), c.loops);
  EXPECT_EQ(model.curves().size(), c.curves);
  EXPECT_EQ(model.vertices().size(), c.vertices);
  EXPECT_TRUE(model.notes().empty());
}

TEST_P(ExampleTopology, IdsAreDeterministic) {
  const Model a = buildExample(GetParam());
  const Model b = buildExample(GetParam());
  ASSERT_EQ(a.curves().size(), b.curves().size());
  for (size_t i = 0; i < a.curves().size(); ++i)
    EXPECT_LT(norm(a.curves()[i].midpoint - b.curves()[i].midpoint), 1e-12) << "curve " << i + 1;
  for (size_t i = 0; i < a.loops().size(); ++i) EXPECT_EQ(a.loops()[i].uses, b.loops()[i].uses);
}

TEST_P(ExampleTopology, LoopsRunCounterClockwiseAroundTheOutwardNormalWithHolesClockwise) {
  const Model model = buildExample(GetParam());
  for (const Surface& s : model.surfaces()) {
    if (!s.planar) continue;
    for (Id loopId : s.loops) {
      const Loop& loop = model.loop(loopId);
      const double area = signedArea(model, loop, s.planeNormal);
      if (loop.outer)
        EXPECT_GT(area, 0) << "surface " << s.id;
      else
        EXPECT_LT(area, 0) << "surface " << s.id;
    }
  }
}

TEST_P(ExampleTopology, DisplayTrianglesCoverEverySurfaceFacingOutAndAreSharedByCopies) {
  const Model model = buildExample(GetParam());
  const Model copy = model;  // made on first use, once for every copy
  for (const Surface& s : model.surfaces()) {
    const TriangleMesh& mesh = copy.displayMesh(s.id);
    ASSERT_FALSE(mesh.triangles.empty()) << "surface " << s.id;
    EXPECT_EQ(&mesh, &model.displayMesh(s.id));
    double area = 0;
    for (const auto& t : mesh.triangles) {
      const Vec3 n =
          0.5 * cross(mesh.points[t[1]] - mesh.points[t[0]], mesh.points[t[2]] - mesh.points[t[0]]);
      area += norm(n);
      if (s.planar) {
        EXPECT_GT(dot(n, s.planeNormal), 0) << "surface " << s.id;
      }
    }
    // Chordal deflection 0.2 % of the diagonal: curved areas within a few per cent.
    EXPECT_NEAR(area, s.area, 0.03 * s.area) << "surface " << s.id;
  }
  EXPECT_TRUE(model.displayNotes().empty());
  EXPECT_THROW((void)model.displayMesh(static_cast<Id>(model.surfaces().size() + 1)), InputError);
}

TEST_P(ExampleTopology, LoopsAreClosedChainsAndAdjacencyIsConsistent) {
  const Model model = buildExample(GetParam());
  for (const Loop& loop : model.loops()) {
    for (size_t i = 0; i < loop.uses.size(); ++i) {
      const CurveUse& use = loop.uses[i];
      const Curve& c = model.curve(use.curve);
      const Id endVertex = use.sense > 0 ? c.end : c.start;
      EXPECT_EQ(endVertex, loop.vertices[(i + 1) % loop.uses.size()]) << "loop " << loop.id;
      const auto& surfaces = model.surfacesOfCurve(use.curve);
      EXPECT_NE(std::find(surfaces.begin(), surfaces.end(), loop.surface), surfaces.end());
    }
  }
  for (const Curve& c : model.curves()) {
    // A closed solid: every curve bounds two surfaces (a seam bounds one, twice).
    EXPECT_GE(c.surfaces.size(), 1u);
    EXPECT_LE(c.surfaces.size(), 2u);
    for (Id v : {c.start, c.end}) {
      const auto& curves = model.curvesOfVertex(v);
      EXPECT_NE(std::find(curves.begin(), curves.end(), c.id), curves.end());
    }
  }
  double total = 0;
  for (const Surface& s : model.surfaces()) total += s.area;
  EXPECT_GT(total, 0);
}

INSTANTIATE_TEST_SUITE_P(AllExamples, ExampleTopology,
                         ::testing::Values("through-hole-block", "blind-hole-block", "cam-shaft",
                                           "plate-holes-4", "fig10-target-hole", "fig11-a",
                                           "fig11-b", "fig11-c", "l-block"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(DisplayMesh, ModelsOfThousandsOfSurfacesAreDrawnWithHalfTheSegmentsPerCircle) {
  // 990 holes: 996 surfaces, full resolution; 1,000 holes: 1,006 surfaces, half (software
  // rendering pays per triangle). Either way each hole wall is whole: its area within 2 %.
  std::map<int, size_t> wallTriangles;
  for (int holes : {990, 1000}) {
    const Model model = buildExample("plate-holes-" + std::to_string(holes));
    const Surface& wall = *std::find_if(model.surfaces().begin(), model.surfaces().end(),
                                        [](const Surface& s) { return !s.planar; });
    const TriangleMesh& mesh = model.displayMesh(wall.id);
    wallTriangles[holes] = mesh.triangles.size();
    double area = 0;
    for (const auto& t : mesh.triangles)
      area += 0.5 * norm(cross(mesh.points[t[1]] - mesh.points[t[0]],
                               mesh.points[t[2]] - mesh.points[t[0]]));
    EXPECT_NEAR(area, wall.area, 0.02 * wall.area) << holes << " holes";
    EXPECT_TRUE(model.displayNotes().empty());
  }
  EXPECT_GE(wallTriangles[990], 60u);  // a smooth cylinder of about 42 segments
  EXPECT_NEAR(static_cast<double>(wallTriangles[1000]), wallTriangles[990] / 2.0, 4.0);
}

TEST(Topology, ThroughHoleBlockSeamIsUsedTwiceInOneLoopAndCirclesHaveOneVertex) {
  const Model model = buildExample("through-hole-block");
  int seams = 0, circles = 0;
  for (const Surface& s : model.surfaces()) {
    if (s.geometry != "cylinder") continue;
    ASSERT_EQ(s.loops.size(), 1u);
    const Loop& loop = model.loop(s.loops[0]);
    ASSERT_EQ(loop.uses.size(), 4u);
    std::map<Id, std::vector<int>> senses;
    for (const CurveUse& u : loop.uses) senses[u.curve].push_back(u.sense);
    for (const auto& [curve, list] : senses) {
      if (list.size() == 2) {
        ++seams;
        EXPECT_EQ(list[0] + list[1], 0) << "a seam is walked once each way";
        EXPECT_EQ(model.curve(curve).surfaces, std::vector<Id>{s.id});
      }
    }
    // The four corners of the unrolled cylinder are square.
    for (double a : loop.interiorAngles) EXPECT_NEAR(a, M_PI / 2, 1e-6);
  }
  for (const Curve& c : model.curves()) {
    if (c.geometry != "circle") continue;
    ++circles;
    EXPECT_TRUE(c.closed);
    EXPECT_EQ(c.start, c.end);
    EXPECT_NEAR(c.length, 2 * M_PI * 0.75, 1e-9);
    // Midpoint of a full circle: opposite its vertex.
    EXPECT_NEAR(norm(c.midpoint - c.startPoint), 1.5, 1e-6);
  }
  EXPECT_EQ(seams, 1);
  EXPECT_EQ(circles, 2);
}

TEST(Topology, ThroughHoleBlockGeometry) {
  const Model model = buildExample("through-hole-block");
  const BoundingBox& box = model.boundingBox();
  EXPECT_NEAR(box.min.x, 0, 1e-6);
  EXPECT_NEAR(box.max.x, 4, 1e-6);
  EXPECT_NEAR(box.max.y, 3, 1e-6);
  EXPECT_NEAR(box.max.z, 2, 1e-6);
  int tops = 0;
  for (const Surface& s : model.surfaces()) {
    if (!s.planar || s.planeNormal.z < 0.5) continue;
    ++tops;
    EXPECT_NEAR(s.area, 12 - M_PI * 0.75 * 0.75, 1e-6);
    EXPECT_NEAR(s.centroid.z, 2, 1e-9);
    EXPECT_EQ(s.loops.size(), 2u);
    const Vec3 n = model.surfaceNormalAt(s.id, {1, 1, 2});
    EXPECT_NEAR(n.z, 1, 1e-9);
    // Box corners: 90 degrees; the hole's one-vertex circle joins itself smoothly (180).
    for (double a : model.loop(s.loops[0]).interiorAngles) EXPECT_NEAR(a, M_PI / 2, 1e-9);
    for (double a : model.loop(s.loops[1]).interiorAngles) EXPECT_NEAR(a, M_PI, 1e-9);
  }
  EXPECT_EQ(tops, 1);
  // The hole wall's outward normal points into the hole, towards the axis.
  for (const Surface& s : model.surfaces()) {
    if (s.geometry != "cylinder") continue;
    const Vec3 n = model.surfaceNormalAt(s.id, {2.75, 1.5, 1});
    EXPECT_NEAR(n.x, -1, 1e-9);
  }
  for (const Curve& c : model.curves()) {
    if (c.geometry != "line") continue;
    EXPECT_NEAR(norm(c.endPoint - c.startPoint), c.length, 1e-9);
    EXPECT_NEAR(norm(c.midpoint - 0.5 * (c.startPoint + c.endPoint)), 0, 1e-9);
    EXPECT_NEAR(dot(c.startTangent, normalized(c.endPoint - c.startPoint)), 1, 1e-9);
  }
}

TEST(Topology, LBlockCapsHaveOneReentrantCornerEach) {
  const Model model = buildExample("l-block");
  int caps = 0;
  for (const Surface& s : model.surfaces()) {
    if (!s.planar || std::abs(s.planeNormal.z) < 0.5) continue;
    ++caps;
    int reentrant = 0, square = 0;
    for (double a : model.loop(s.loops[0]).interiorAngles) {
      if (std::abs(a - 1.5 * M_PI) < 1e-9) ++reentrant;
      if (std::abs(a - 0.5 * M_PI) < 1e-9) ++square;
    }
    EXPECT_EQ(reentrant, 1);
    EXPECT_EQ(square, 5);
  }
  EXPECT_EQ(caps, 2);
  // 2 caps x 5 + 6 side faces x 4 = 34 square corners.
  EXPECT_EQ(countAngles(model, 90), 34);
}

TEST(Topology, CamFlanksJoinTangentially) {
  const Model model = buildExample("cam-shaft");
  // Cam profile joints (4 on each cap loop) are smooth: 180 degrees.
  int smooth = 0;
  for (const Surface& s : model.surfaces())
    if (s.planar && s.loops.size() == 2 && model.loop(s.loops[0]).uses.size() == 4)
      for (double a : model.loop(s.loops[0]).interiorAngles)
        if (std::abs(a - M_PI) < 1e-6) ++smooth;
  EXPECT_EQ(smooth, 8);
  const auto sweeps = sweepsByDirection(model, {0, 0, -1});
  ASSERT_EQ(sweeps.size(), 1u);
  EXPECT_EQ(sweeps[0].sources.size(), 2u);  // cylinder top and cam top
  EXPECT_EQ(sweeps[0].targets.size(), 1u);  // cam bottom
}

TEST(Topology, ExampleSweepsFollowTheMinusZConvention) {
  auto count = [](const std::string& name) {
    const auto s = sweepsByDirection(buildExample(name), {0, 0, -1});
    return std::pair{s[0].sources.size(), s[0].targets.size()};
  };
  EXPECT_EQ(count("through-hole-block"), (std::pair<size_t, size_t>{1, 1}));
  EXPECT_EQ(count("blind-hole-block"), (std::pair<size_t, size_t>{2, 1}));
  EXPECT_EQ(count("fig10-target-hole"), (std::pair<size_t, size_t>{1, 2}));
  EXPECT_EQ(count("fig11-b"), (std::pair<size_t, size_t>{2, 2}));
}

TEST(Topology, PlateHolesScalesAndRejectsBadN) {
  const Model model = buildExample("plate-holes-100");
  EXPECT_EQ(model.surfaces().size(), 106u);
  EXPECT_EQ(model.curves().size(), 12u + 300u);
  EXPECT_THROW((void)buildExample("plate-holes-0"), InputError);
  EXPECT_THROW((void)buildExample("plate-holes-x"), InputError);
  EXPECT_THROW((void)buildExample("plate-holes-200000"), InputError);
}

TEST(Topology, UnknownIdsAndExamplesGiveNamedErrors) {
  const Model model = buildExample("l-block");
  try {
    (void)model.curve(99);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "curve 99 does not exist (the model has 18 curves)");
  }
  EXPECT_THROW((void)model.surface(0), InputError);
  EXPECT_EQ(displayName(EntityKind::Curve, 12), "curve 12");
  try {
    (void)loadModel("example:no-such");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown example 'no-such'"), std::string::npos);
  }
}
