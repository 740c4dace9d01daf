// A real mesher's check of the hand-off: for every example, the exported .geo is meshed by
// Debian's gmsh (-2), the mesh is read back, and every curve must carry exactly our intervals
// (curves found by their bounding boxes, not by assuming Gmsh's tags) and every transfinite
// mapped surface must be all quads, (sum of i intervals) x (sum of j intervals) of them. A
// deliberately wrong assignment must fail the same check.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "iastudio/examples.h"
#include "iastudio/export.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "iastudio/sweep.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

struct Mesh {
  std::map<int, BoundingBox> curves, surfaces;
  std::map<int, int> curveInteriorNodes;
  std::map<int, std::pair<int, int>> surfaceElements;  // quads, others
};

Mesh readMsh4(const fs::path& path) {
  Mesh mesh;
  std::ifstream in(path);
  std::string line;
  auto readBox = [](std::istringstream& s) {
    double v[6];
    for (double& x : v) s >> x;
    BoundingBox b;
    b.add({v[0], v[1], v[2]});
    b.add({v[3], v[4], v[5]});
    return b;
  };
  while (std::getline(in, line)) {
    if (line == "$Entities") {
      int points = 0, curves = 0, surfaces = 0, volumes = 0;
      in >> points >> curves >> surfaces >> volumes;
      std::getline(in, line);
      for (int i = 0; i < points; ++i) std::getline(in, line);
      for (int i = 0; i < curves + surfaces; ++i) {
        std::getline(in, line);
        std::istringstream s(line);
        int tag = 0;
        s >> tag;
        (i < curves ? mesh.curves : mesh.surfaces)[tag] = readBox(s);
      }
    } else if (line == "$Nodes") {
      long blocks = 0, nodes = 0, lo = 0, hi = 0;
      in >> blocks >> nodes >> lo >> hi;
      for (long b = 0; b < blocks; ++b) {
        int dim = 0, tag = 0, parametric = 0;
        long n = 0;
        in >> dim >> tag >> parametric >> n;
        std::getline(in, line);
        for (long k = 0; k < 2 * n; ++k) std::getline(in, line);
        if (dim == 1) mesh.curveInteriorNodes[tag] += static_cast<int>(n);
      }
    } else if (line == "$Elements") {
      long blocks = 0, elements = 0, lo = 0, hi = 0;
      in >> blocks >> elements >> lo >> hi;
      for (long b = 0; b < blocks; ++b) {
        int dim = 0, tag = 0, type = 0;
        long n = 0;
        in >> dim >> tag >> type >> n;
        std::getline(in, line);
        for (long k = 0; k < n; ++k) std::getline(in, line);
        if (dim == 2)
          (type == 3 ? mesh.surfaceElements[tag].first : mesh.surfaceElements[tag].second) +=
              static_cast<int>(n);
      }
    }
  }
  return mesh;
}

bool sameBox(const BoundingBox& a, const BoundingBox& b, double tol) {
  return norm(a.min - b.min) < tol && norm(a.max - b.max) < tol;
}

/// Meshes the export with gmsh and lists every way the mesh differs from the intervals.
std::vector<std::string> gmshDisagreements(const Model& model, const ConstraintSystem& system,
                                           const std::vector<long>& intervals,
                                           const std::string& name,
                                           int* structuredSurfaces = nullptr) {
  const fs::path dir = fs::temp_directory_path() / ("iastudio-gmsh-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path step = dir / (name + ".step"), geo = dir / (name + ".geo"),
                 msh = dir / (name + ".msh"), log = dir / (name + ".log");
  writeStep(model, step.string());
  std::ofstream(geo) << gmshGeo(model, system, intervals, step.string());
  const std::string command = "gmsh -2 -format msh4 -o '" + msh.string() + "' '" + geo.string() +
                              "' > '" + log.string() + "' 2>&1";
  std::vector<std::string> problems;
  if (std::system(command.c_str()) != 0) problems.push_back("gmsh failed");
  std::ifstream logIn(log);
  for (std::string line; std::getline(logIn, line);)
    if (line.rfind("Error", 0) == 0) problems.push_back(line);
  const Mesh mesh = readMsh4(msh);
  const double tol = 1e-4 * model.boundingBox().diagonal();
  for (const Curve& c : model.curves()) {
    int found = 0;
    for (const auto& [tag, box] : mesh.curves) {
      if (!sameBox(box, c.box, tol)) continue;
      ++found;
      const int want = static_cast<int>(intervalOf(intervals, c.id)) - 1;
      const int got = mesh.curveInteriorNodes.count(tag) ? mesh.curveInteriorNodes.at(tag) : 0;
      if (got != want)
        problems.push_back("curve " + std::to_string(c.id) + ": " + std::to_string(got + 1) +
                           " intervals in Gmsh, " + std::to_string(want + 1) + " assigned");
    }
    if (found != 1)
      problems.push_back("curve " + std::to_string(c.id) + ": " + std::to_string(found) +
                         " Gmsh curves match");
  }
  for (const SurfaceAnalysis& a : system.surfaces) {
    if (a.scheme != Scheme::Map) continue;
    const Surface& s = model.surface(a.surface);
    const Loop& loop = model.loop(s.loops[0]);
    bool seamed = false;
    long ni = 0, nj = 0;
    for (size_t k = 0; k < loop.uses.size(); ++k) {
      for (size_t m = k + 1; m < loop.uses.size(); ++m)
        seamed = seamed || loop.uses[k].curve == loop.uses[m].curve;
      const long x = intervalOf(intervals, loop.uses[k].curve);
      if (a.loops[0].labels[k] == Label::PlusI) ni += x;
      if (a.loops[0].labels[k] == Label::PlusJ) nj += x;
    }
    if (seamed) continue;  // Gmsh cannot make periodic faces transfinite (see export.h)
    for (const auto& [tag, box] : mesh.surfaces) {
      if (!sameBox(box, s.box, tol)) continue;
      if (structuredSurfaces) ++*structuredSurfaces;
      const auto [quads, others] =
          mesh.surfaceElements.count(tag) ? mesh.surfaceElements.at(tag) : std::pair{0, 0};
      if (others != 0 || quads != ni * nj)
        problems.push_back("surface " + std::to_string(s.id) + ": " + std::to_string(quads) +
                           " quads and " + std::to_string(others) + " other elements, not a " +
                           std::to_string(ni) + " x " + std::to_string(nj) + " structured mesh");
    }
  }
  fs::remove_all(dir);
  return problems;
}

ConstraintSystem intendedSystem(const Model& m) {
  Settings settings;
  for (const SweepSpec& d : intendedSweeps(m)) settings.sweeps[d.volume] = d;
  return buildConstraintSystem(m, settings);
}

}  // namespace

TEST(GmshCheck, EveryExampleMeshesWithExactlyOurIntervals) {
  ASSERT_EQ(std::system("gmsh --version > /dev/null 2>&1"), 0)
      << "install gmsh (cmake/setup.sh does)";
  for (const char* name : {"through-hole-block", "blind-hole-block", "cam-shaft", "plate-holes-4",
                           "fig10-target-hole", "fig11-a", "fig11-b", "fig11-c", "l-block"}) {
    SCOPED_TRACE(name);
    const Model m = buildExample(name);
    const ConstraintSystem system = intendedSystem(m);
    const ModelSolution solution = solveModel(m, system);
    ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
    int structured = 0;
    const auto problems = gmshDisagreements(m, system, solution.result.x, name, &structured);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_GE(structured, 4);  // the side walls at least
    std::cout << name << ": " << m.curves().size() << " curves agree, " << structured
              << " mapped surfaces structured\n";
  }
}

TEST(GmshCheck, MappedFacesWithSideVerticesAreStructuredOnOurCorners) {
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
  int structured = 0;
  const auto problems = gmshDisagreements(m, system, solution.result.x, "split-top", &structured);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_EQ(structured, 7);  // every face: four walls, the two source halves, the target
}

TEST(GmshCheck, AWrongAssignmentFailsTheCheckNamingTheFace) {
  ASSERT_EQ(std::system("gmsh --version > /dev/null 2>&1"), 0)
      << "install gmsh (cmake/setup.sh does)";
  const Model m = buildExample("cam-shaft");
  const ConstraintSystem system = intendedSystem(m);
  std::vector<long> x = solveModel(m, system).result.x;
  ASSERT_TRUE(gmshDisagreements(m, system, x, "cam-shaft-right").empty());
  // One more interval on a side of a mapped flank: its opposite sides no longer match.
  Id changed = 0;
  for (const SurfaceAnalysis& a : system.surfaces)
    if (a.scheme == Scheme::Map && m.surface(a.surface).planar) {
      x[static_cast<size_t>(m.loop(a.loops[0].loop).uses[0].curve - 1)] += 1;
      changed = a.surface;
      break;
    }
  ASSERT_NE(changed, 0);
  const auto problems = gmshDisagreements(m, system, x, "cam-shaft-wrong");
  const std::string prefix = "surface " + std::to_string(changed) + ": ";
  bool named = false;
  for (const std::string& p : problems)
    named = named || (p.rfind(prefix, 0) == 0 && p.find("structured mesh") != std::string::npos);
  EXPECT_TRUE(named) << "no disagreement names " << prefix << " (" << problems.size() << " found)";
}
