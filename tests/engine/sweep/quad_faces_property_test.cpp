// Property test: on 300 seeded random parts no one tuned to (test_solids.h, randomFeatureSolid:
// star, L, U and T profiles, rounded edges, bosses, through, blind and coaxial holes, random seams
// and turns), swept along -z and with the automatic sweep, the solver's actual answer must mesh
// with quads: every face's boundary even and at least 4 (any quad mesh: 4 * quads = 2 * interior
// + boundary), and one layer index per vertex by an independent count along the vertical curves
// (support/layer_count.h), so every mapped side and every linking set agrees.
// IASTUDIO_DUMP_DIR=DIR writes each model without an answer there as BREP, to reproduce it.

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <map>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "support/layer_count.h"
#include "support/test_solids.h"

using namespace iastudio;

namespace {

struct Tally {
  int models = 0, refused = 0, solved = 0, oddFaces = 0, smallFaces = 0, layerClashes = 0;
  int failedModels = 0;     // models with any odd or small face or a layer clash
  int submapConflicts = 0;  // proved infeasible by a submap's own rows and its non-overlap row
  std::vector<std::string> failures;  // the first few, for the message
  void fail(const std::string& what) {
    if (failures.size() < 8) failures.push_back(what);
  }
};

void check(const Model& m, const Settings& settings, const std::string& name, Tally& t) {
  ++t.models;
  ConstraintSystem system;
  try {
    system = buildConstraintSystem(m, settings);
  } catch (const InputError& e) {
    ++t.refused;
    t.fail(name + ": refused: " + e.what());
    return;
  }
  const ModelSolution solution = solveModel(m, system, 20);
  const SolveStatus status = solution.result.status;
  if (status == SolveStatus::Infeasible &&
      solution.result.explanation.find("non-overlap") != std::string::npos)
    ++t.submapConflicts;
  if (status != SolveStatus::Optimal && status != SolveStatus::Feasible) {
    t.fail(name + ": " + solveStatusName(status) + ": " + solution.result.explanation);
    if (const char* dump = std::getenv("IASTUDIO_DUMP_DIR"))
      writeBrep(m, std::string(dump) + "/" + name + ".brep");
    return;
  }
  ++t.solved;
  const int failuresBefore = t.oddFaces + t.smallFaces + t.layerClashes;
  const std::vector<long>& x = solution.result.x;
  for (const Surface& f : m.surfaces()) {
    long sum = 0;
    for (Id loopId : f.loops)
      for (const CurveUse& u : m.loop(loopId).uses) sum += x[static_cast<size_t>(u.curve - 1)];
    if (sum % 2 != 0) {
      ++t.oddFaces;
      t.fail(name + ": surface " + std::to_string(f.id) + " has an odd boundary, " +
             std::to_string(sum));
    } else if (sum < 4) {
      ++t.smallFaces;
      t.fail(name + ": surface " + std::to_string(f.id) + " has a boundary of " +
             std::to_string(sum) + " (< 4)");
    }
  }
  std::map<Id, long> level;
  if (const auto clash = test::layerClash(m, x, level)) {
    ++t.layerClashes;
    t.fail(name + ": " + *clash);
  }
  t.failedModels += t.oddFaces + t.smallFaces + t.layerClashes > failuresBefore;
}

std::string report(const char* mode, const Tally& t) {
  std::string s = std::string(mode) + ": models " + std::to_string(t.models) + ", refused " +
                  std::to_string(t.refused) + ", solved " + std::to_string(t.solved) +
                  ", odd faces " + std::to_string(t.oddFaces) + ", faces under 4 " +
                  std::to_string(t.smallFaces) + ", layer clashes " +
                  std::to_string(t.layerClashes) + ", models failing a check " +
                  std::to_string(t.failedModels) + ", infeasible by a submap's own rows " +
                  std::to_string(t.submapConflicts) + "\n";
  for (const std::string& f : t.failures) s += "  " + f + "\n";
  return s;
}

}  // namespace

TEST(QuadFacesProperty, RandomPartsMeshWithQuadsSweptDownAndAutomatically) {
  constexpr unsigned kModels = 300;
  Tally down, automatic;
  std::map<std::string, int> profiles;
  int rounded = 0, bosses = 0, through = 0, blindTop = 0, blindBottom = 0, coaxial = 0;
  for (unsigned seed = 1; seed <= kModels; ++seed) {
    const test::FeatureSolid solid = test::randomFeatureSolid(seed);
    ++profiles[solid.profile];
    rounded += solid.roundedEdges, bosses += solid.bosses, through += solid.throughHoles;
    blindTop += solid.blindTop, blindBottom += solid.blindBottom, coaxial += solid.coaxialPairs;
    const std::string name = "seed " + std::to_string(seed) + " (" + solid.profile + ")";
    Settings byDirection;
    byDirection.sweeps[1].direction = Vec3{0, 0, -1};
    check(solid.model, byDirection, name + " -z", down);
    Settings byItself;
    byItself.sweeps[1].automatic = true;
    check(solid.model, byItself, name + " auto", automatic);
  }
  std::cout << "profiles:";
  for (const auto& [kind, n] : profiles) std::cout << " " << kind << " " << n;
  std::cout << "; rounded edges " << rounded << ", bosses " << bosses << ", through holes "
            << through << ", blind from the top " << blindTop << ", from the bottom " << blindBottom
            << ", coaxial pairs " << coaxial << "\n"
            << report("-z", down) << report("auto", automatic);
  for (const Tally* t : {&down, &automatic}) {
    EXPECT_EQ(t->oddFaces, 0);
    EXPECT_EQ(t->smallFaces, 0);
    EXPECT_EQ(t->layerClashes, 0);
    EXPECT_EQ(t->solved + t->refused, t->models) << "a sweepable model without an answer";
    // A submap whose own rows cannot hold falls back to paving (submap_soundness.h), so no
    // model is proved infeasible by them (seed 249 was, swept automatically).
    EXPECT_EQ(t->submapConflicts, 0);
  }
  // Every part here is sweepable along -z by construction.
  EXPECT_EQ(down.refused, 0);
  // The generator covers the features (so a change to it cannot silently thin them out).
  for (const char* kind : {"star", "L", "U", "T"}) EXPECT_GT(profiles[kind], 50) << kind;
  EXPECT_GT(rounded, 150);
  EXPECT_GT(bosses, 100);
  EXPECT_GT(through, 100);
  EXPECT_GT(blindTop, 100);
  EXPECT_GT(blindBottom, 100);
  EXPECT_GT(coaxial, 100);
}
