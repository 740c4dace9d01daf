// A real mesher's check of the hand-off (gmsh_check.h): for every example, the exported .geo is
// meshed by Debian's gmsh (-2, quads everywhere: transfinite mapped faces, Blossom recombination
// elsewhere), the mesh is read back, Gmsh's curves and faces are found by geometry alone, and
// every curve must carry exactly our intervals, every face must be all quads and every mapped
// face (sum i) x (sum j) quads. Deliberately wrong assignments must fail the same check, naming
// the face.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "iastudio/examples.h"
#include "iastudio/gmsh_check.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

ConstraintSystem intendedSystem(const Model& m) {
  Settings settings;
  for (const SweepSpec& d : intendedSweeps(m)) settings.sweeps[d.volume] = d;
  return buildConstraintSystem(m, settings);
}

bool names(const std::vector<std::string>& problems, const std::string& prefix,
           const std::string& words) {
  for (const std::string& p : problems)
    if (p.rfind(prefix, 0) == 0 && p.find(words) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string all;
  for (const std::string& l : lines) all += l + "\n";
  return all;
}

void requireGmsh() {
  ASSERT_EQ(std::system("gmsh --version > /dev/null 2>&1"), 0)
      << "install gmsh (cmake/setup.sh does)";
}

}  // namespace

TEST(GmshCheck, EveryExampleMeshesAllQuadsWithExactlyOurIntervals) {
  requireGmsh();
  for (const char* name : {"through-hole-block", "blind-hole-block", "cam-shaft", "plate-holes-4",
                           "plate-holes-7", "fig10-target-hole", "fig11-a", "fig11-b", "fig11-c",
                           "l-block", "bolted-plates", "stacked-blocks-4"}) {
    SCOPED_TRACE(name);
    const Model m = buildExample(name);
    const ConstraintSystem system = intendedSystem(m);
    const ModelSolution solution = solveModel(m, system);
    ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
    const GmshCheckResult check = checkWithGmsh(m, system, solution);
    EXPECT_TRUE(check.passed()) << check.problems.front();
    EXPECT_TRUE(check.gmshShortfalls.empty()) << check.gmshShortfalls.front();
    EXPECT_EQ(check.curvesAgreeing, static_cast<int>(m.curves().size()));
    EXPECT_EQ(check.facesAllQuads, static_cast<int>(m.surfaces().size()));
    EXPECT_EQ(check.triangles, 0);
    EXPECT_EQ(check.otherElements, 0);
    EXPECT_GT(check.quads, 0);
    EXPECT_GE(check.structuredFaces, 4);  // the side walls at least
    std::cout << name << ": " << gmshCheckSummary(check) << "\n";
  }
}

TEST(GmshCheck, MappedFacesWithSideVerticesAreStructuredOnOurCorners) {
  requireGmsh();
  // The block's top is split in two: its front and back are mapped with 5 vertices, which Gmsh
  // cannot make transfinite unless told the 4 corners.
  const Model m = importModel((fs::path(IASTUDIO_ASSETS_DIR) / "split-top-block.step").string());
  Settings settings;
  settings.sweeps[1].direction = Vec3{0, 0, -1};
  const ConstraintSystem system = buildConstraintSystem(m, settings);
  int withSideVertex = 0;
  for (const SurfaceAnalysis& a : system.surfaces)
    withSideVertex += a.scheme == Scheme::Map && m.loop(a.loops[0].loop).vertices.size() == 5;
  ASSERT_EQ(withSideVertex, 2);
  const ModelSolution solution = solveModel(m, system);
  ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
  const GmshCheckResult check = checkWithGmsh(m, system, solution);
  EXPECT_TRUE(check.allQuads()) << (check.problems.empty() ? check.gmshShortfalls.front()
                                                           : check.problems.front());
  EXPECT_EQ(check.structuredFaces, 7);  // every face: four walls, the two source halves, the target
}

TEST(GmshCheck, AMismatchedMappedFaceFailsTheCheckNamingTheFace) {
  requireGmsh();
  const Model m = buildExample("cam-shaft");
  const ConstraintSystem system = intendedSystem(m);
  ModelSolution solution = solveModel(m, system);
  ASSERT_TRUE(checkWithGmsh(m, system, solution).allQuads());
  // One more interval on a side of a mapped flank: its opposite sides no longer match.
  Id changed = 0;
  for (const SurfaceAnalysis& a : system.surfaces)
    if (a.scheme == Scheme::Map && m.surface(a.surface).planar) {
      solution.result.x[static_cast<size_t>(m.loop(a.loops[0].loop).uses[0].curve - 1)] += 1;
      changed = a.surface;
      break;
    }
  ASSERT_NE(changed, 0);
  const GmshCheckResult check = checkWithGmsh(m, system, solution);
  EXPECT_FALSE(check.passed());
  EXPECT_TRUE(names(check.problems, "surface " + std::to_string(changed) + " ", "structured") ||
              names(check.problems, "surface " + std::to_string(changed) + " ", "no all-quad mesh"))
      << check.problems.size() << " problems, none names surface " << changed << ": "
      << joined(check.problems);
}

TEST(GmshCheck, AnOddPavedFaceFailsTheAllQuadCheckNamingTheFace) {
  requireGmsh();
  // The hole bottom of the blind-hole block is a disc (paved). With an odd number of intervals
  // round it no all-quad mesh of it exists (4 quads = 2 interior + boundary edges), whatever
  // Gmsh does; the check must say so for that face.
  const Model m = buildExample("blind-hole-block");
  const ConstraintSystem system = intendedSystem(m);
  ModelSolution solution = solveModel(m, system);
  Id disc = 0;
  for (const SurfaceAnalysis& a : system.surfaces) {
    const Surface& s = m.surface(a.surface);
    if (s.loops.size() == 1 && a.scheme == Scheme::Pave) disc = s.id;
  }
  ASSERT_NE(disc, 0) << "no paved disc";
  const Id circle = m.loop(m.surface(disc).loops[0]).uses[0].curve;
  solution.result.x[static_cast<size_t>(circle - 1)] += 1;
  const GmshCheckResult check = checkWithGmsh(m, system, solution);
  EXPECT_FALSE(check.allQuads());
  EXPECT_TRUE(names(check.problems, "surface " + std::to_string(disc) + " (pave)",
                    "odd: no all-quad mesh exists"))
      << joined(check.problems);
  EXPECT_GT(check.triangles, 0);
}

TEST(GmshCheck, NoGmshIsAClearProblemNotACrash) {
  const Model m = buildExample("through-hole-block");
  const ConstraintSystem system = intendedSystem(m);
  const ModelSolution solution = solveModel(m, system);
  GmshCheckOptions options;
  options.gmsh = "/nonexistent/gmsh";
  const GmshCheckResult check = checkWithGmsh(m, system, solution, options);
  EXPECT_FALSE(check.passed());
  EXPECT_TRUE(names(check.problems, "gmsh not found", "/nonexistent/gmsh"))
      << check.problems.front();
}

TEST(GmshCheck, TouchingVolumesKeepTheirOwnCountsOnCoincidentCurves) {
  requireGmsh();
  // Two unit-section boxes side by side, not merged (made by gmsh: Box {0,0,0,1,1,1} and
  // {1,0,0,2,1,1}): the four curves of the face where they touch exist once per volume at the
  // same place. Sized 0.1 and 0.5, each volume's copy carries its own count (10 and 2): the
  // export must set each on its own volume's Gmsh curve, which geometry alone cannot tell apart.
  const Model m = importModel((fs::path(IASTUDIO_DATA_DIR) / "two-touching-boxes.step").string());
  ASSERT_EQ(m.volumes().size(), 2u);
  Settings settings;
  settings.volumes[1].size = 0.1;
  settings.volumes[2].size = 0.5;
  const ConstraintSystem system = buildConstraintSystem(m, settings);
  const ModelSolution solution = solveModel(m, system);
  ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
  int coincidentPairs = 0;
  for (const Curve& a : m.curves())
    for (const Curve& b : m.curves())
      if (a.id < b.id && norm(a.midpoint - b.midpoint) < 1e-9) {
        ++coincidentPairs;
        EXPECT_NE(intervalOf(solution.result.x, a.id), intervalOf(solution.result.x, b.id));
      }
  EXPECT_EQ(coincidentPairs, 4);
  const GmshCheckResult check = checkWithGmsh(m, system, solution);
  EXPECT_TRUE(check.allQuads()) << joined(check.problems) << joined(check.gmshShortfalls);
  EXPECT_EQ(check.curvesAgreeing, 24);
  EXPECT_EQ(check.structuredFaces, 12);
}
