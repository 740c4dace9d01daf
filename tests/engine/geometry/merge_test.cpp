// Imprint and merge: shared surfaces and curves with several owners, deterministic ids, the
// readiness report of touching surfaces, refusals, and assemblies swept and solved as one
// problem (checked by a layer count from geometry alone).

#include "iastudio/merge.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "iastudio/model_json.h"
#include "iastudio/model_problem.h"
#include "iastudio/solver.h"
#include "iastudio/sweep.h"
#include "support/layer_count.h"

using namespace iastudio;
namespace fs = std::filesystem;

namespace {

std::string data(const std::string& name) { return (fs::path(IASTUDIO_DATA_DIR) / name).string(); }

/// Ids of the curves that are vertical lines through (x, y).
std::set<Id> verticalCurvesAt(const Model& m, double x, double y) {
  std::set<Id> ids;
  for (const Curve& c : m.curves())
    if (c.geometry == "line" && std::abs(c.startTangent.z) > 0.999 &&
        std::hypot(c.startPoint.x - x, c.startPoint.y - y) < 1e-6)
      ids.insert(c.id);
  return ids;
}

long intervalsOf(const std::vector<long>& x, Id curve) { return x[static_cast<size_t>(curve - 1)]; }

ConstraintSystem sweptAlongMinusZ(const Model& m) {
  Settings settings;
  for (const Volume& v : m.volumes()) settings.sweeps[v.id].direction = Vec3{0, 0, -1};
  return buildConstraintSystem(m, settings);
}

}  // namespace

TEST(Merge, TouchingBoxesShareOneFaceItsFourCurvesAndVertices) {
  const Model apart = importModel(data("two-touching-boxes.step"));
  ASSERT_EQ(apart.volumes().size(), 2u);
  ASSERT_EQ(apart.surfaces().size(), 12u);
  const std::vector<SurfaceContact> contacts = unmergedContacts(apart);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].volume, 1);
  EXPECT_EQ(contacts[0].otherVolume, 2);
  EXPECT_EQ(contactText(contacts[0]),
            "surface " + std::to_string(contacts[0].surface) + " of volume 1 overlaps surface " +
                std::to_string(contacts[0].otherSurface) + " of volume 2 but is not merged");

  const MergeResult merged = imprintAndMerge(apart);
  const Model& m = merged.model;
  EXPECT_EQ(m.volumes().size(), 2u);
  EXPECT_EQ(m.surfaces().size(), 11u);
  EXPECT_EQ(m.curves().size(), 20u);
  EXPECT_EQ(m.vertices().size(), 12u);
  const SharedEntities shared = sharedEntities(m);
  ASSERT_EQ(shared.surfaces.size(), 1u);
  EXPECT_EQ(shared.curves.size(), 4u);
  const Surface& face = m.surface(shared.surfaces[0]);
  EXPECT_EQ(face.volumes, (std::vector<Id>{1, 2}));
  EXPECT_EQ(outwardSense(face, 1), 1);
  EXPECT_EQ(outwardSense(face, 2), -1);
  // Both volumes list it; nothing is left to merge.
  for (const Volume& v : m.volumes())
    EXPECT_TRUE(std::count(v.surfaces.begin(), v.surfaces.end(), face.id)) << v.id;
  EXPECT_TRUE(unmergedContacts(m).empty());
}

TEST(Merge, IsDeterministicIdempotentAndSurvivesAStepRoundTrip) {
  const Model a = buildExample("stacked-blocks-3");
  const Model b = buildExample("stacked-blocks-3");
  EXPECT_EQ(modelToJson(a, {}), modelToJson(b, {}));
  // Merging a merged model changes nothing.
  const MergeResult again = imprintAndMerge(a);
  EXPECT_TRUE(again.contacts.empty());
  EXPECT_EQ(modelToJson(again.model, {}), modelToJson(a, {}));
  // BREP keeps the shared surfaces shared; STEP holds the volumes apart, imprinted, and a merge
  // after reading gives the same model again.
  const fs::path file =
      fs::temp_directory_path() / ("iastudio-merge-test-" + std::to_string(::getpid()) + ".brep");
  writeBrep(a, file.string());
  const Model read = importModel(file.string());
  fs::remove(file);
  const fs::path step = fs::path(file).replace_extension(".step");
  writeStep(a, step.string());
  const Model apart = importModel(step.string());
  fs::remove(step);
  EXPECT_TRUE(sharedEntities(apart).surfaces.empty());
  EXPECT_EQ(unmergedContacts(apart).size(), 2u);
  const Model again2 = imprintAndMerge(apart).model;
  EXPECT_EQ(sharedEntities(again2).curves, sharedEntities(a).curves);
  ASSERT_EQ(again2.loops().size(), a.loops().size());
  for (size_t i = 0; i < a.loops().size(); ++i)
    EXPECT_EQ(again2.loops()[i].uses, a.loops()[i].uses);
  EXPECT_EQ(sharedEntities(read).surfaces, sharedEntities(a).surfaces);
  EXPECT_EQ(sharedEntities(read).curves, sharedEntities(a).curves);
  ASSERT_EQ(read.loops().size(), a.loops().size());
  for (size_t i = 0; i < a.loops().size(); ++i) EXPECT_EQ(read.loops()[i].uses, a.loops()[i].uses);
}

TEST(Merge, OverlappingVolumesAreRefusedNamingTheVolume) {
  const Model m = importModel(data("two-overlapping-boxes.step"));
  try {
    (void)imprintAndMerge(m);
    FAIL() << "overlapping volumes were merged";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("volume 1 overlaps another volume"), std::string::npos)
        << e.what();
  }
}

TEST(Merge, BoltedPlatesShareTheHoleWallsWithTheStudAndTieTheirSweeps) {
  // Hand-derived from the construction (examples.cpp): the plates meet at z = 1 (one face), the
  // stud fills both plate holes and the nut's (three walls), the nut's top lies on the lower
  // plate's bottom (one face): 5 shared surfaces. Shared curves: the stud's circles at z = 2, 1,
  // 0 and -0.5, the seam segments of the three shared walls, the plates' 4 edges at z = 1 and
  // the nut's 6 top edges: 17.
  const Model m = buildExample("bolted-plates");
  ASSERT_EQ(m.volumes().size(), 4u);
  const SharedEntities shared = sharedEntities(m);
  EXPECT_EQ(shared.surfaces.size(), 5u);
  EXPECT_EQ(shared.curves.size(), 17u);
  // The stud's seam at x = 3.5, y = 2: five segments (above the plates, in each plate, in the
  // nut, below it); the three inside are shared with the plate or nut around them.
  const std::set<Id> seam = verticalCurvesAt(m, 3.5, 2);
  ASSERT_EQ(seam.size(), 5u);
  std::map<double, Id> seamByHeight;  // by the segment's lower end, to 0.1 (2 is 1.9999...)
  for (Id c : seam)
    seamByHeight[std::round(10 * std::min(m.curve(c).startPoint.z, m.curve(c).endPoint.z)) / 10] =
        c;
  const Id inUpper = seamByHeight.at(1.0), inLower = seamByHeight.at(0.0),
           inNut = seamByHeight.at(-0.5);
  EXPECT_EQ(curveVolumes(m, m.curve(inUpper)), (std::vector<Id>{1, 3}));
  EXPECT_EQ(curveVolumes(m, m.curve(inLower)), (std::vector<Id>{2, 3}));
  EXPECT_EQ(curveVolumes(m, m.curve(inNut)), (std::vector<Id>{3, 4}));

  const ConstraintSystem system = sweptAlongMinusZ(m);
  ASSERT_EQ(system.sweeps.size(), 4u);
  ASSERT_TRUE(system.unswept.empty());
  // The rows that tie each plate's sweep to the stud's: the plate's through-hole row sets the
  // shared seam segment equal to the plate's own vertical edge.
  const std::set<Id> corner = verticalCurvesAt(m, 0, 0);  // one per plate
  ASSERT_EQ(corner.size(), 2u);
  const Id upperEdge = *std::find_if(corner.begin(), corner.end(), [&](Id c) {
    return std::min(m.curve(c).startPoint.z, m.curve(c).endPoint.z) > 0.5;
  });
  bool tiesUpper = false;
  for (const ConstraintRow& row : system.rows) {
    if (row.origin.kind != RowKind::SweepPath && row.origin.kind != RowKind::SweepCycle) continue;
    std::set<Id> curves;
    for (const Term& t : row.terms) curves.insert(t.curve);
    tiesUpper = tiesUpper || (curves == std::set<Id>{inUpper, upperEdge});
  }
  EXPECT_TRUE(tiesUpper) << "no sweep row ties curve " << inUpper << " to curve " << upperEdge;

  const SolveResult r = solveProblem(problemFromSystem(m, system));
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  for (const ConstraintRow& row : system.rows) EXPECT_TRUE(row.satisfiedBy(r.x)) << row.text;
  // Every volume's layers from geometry alone: no vertex needs two layers, and the stud's layers
  // are the plates' and the nut's plus its two free ends.
  std::map<Id, long> level;
  EXPECT_EQ(test::layerClash(m, r.x, level), std::nullopt);
  long studLayers = 0;
  for (Id c : seam) studLayers += intervalsOf(r.x, c);
  EXPECT_EQ(studLayers, intervalsOf(r.x, seamByHeight.at(2.0)) + intervalsOf(r.x, inUpper) +
                            intervalsOf(r.x, inLower) + intervalsOf(r.x, inNut) +
                            intervalsOf(r.x, seamByHeight.at(-0.8)));
  EXPECT_EQ(intervalsOf(r.x, inUpper), intervalsOf(r.x, upperEdge));
}

TEST(Merge, StackedBlocksSweptVolumeByVolumeGiveEveryBlockOneLayerCount) {
  const Model m = buildExample("stacked-blocks-4");
  ASSERT_EQ(m.volumes().size(), 4u);
  // Three contacts, each one face (the blocks' rectangles minus both holes).
  EXPECT_EQ(sharedEntities(m).surfaces.size(), 3u);
  for (bool automatic : {false, true}) {
    SCOPED_TRACE(automatic ? "auto-sweep" : "sweep along -z");
    Settings settings;
    for (const Volume& v : m.volumes()) {
      if (automatic)
        settings.sweeps[v.id].automatic = true;
      else
        settings.sweeps[v.id].direction = Vec3{0, 0, -1};
    }
    const ConstraintSystem system = buildConstraintSystem(m, settings);
    ASSERT_EQ(system.sweeps.size(), 4u);
    EXPECT_TRUE(system.unswept.empty());
    const SolveResult r = solveProblem(problemFromSystem(m, system));
    ASSERT_EQ(r.status, SolveStatus::Optimal);
    // Independent of the sweep analysis: a layer per vertex from vertical curves alone.
    std::map<Id, long> level;
    EXPECT_EQ(test::layerClash(m, r.x, level), std::nullopt);
    // Each block: its four corner edges and its hole's seam have one count.
    for (int k = 0; k < 4; ++k) {
      std::set<long> counts;
      for (const Curve& c : m.curves()) {
        const double z0 = std::min(c.startPoint.z, c.endPoint.z);
        if (c.geometry == "line" && std::abs(c.startTangent.z) > 0.999 && std::abs(z0 - k) < 1e-9)
          counts.insert(intervalsOf(r.x, c.id));
      }
      EXPECT_EQ(counts.size(), 1u) << "block " << k + 1;
    }
  }
}
