// A submap whose own rows cannot hold (its i or j rows with the non-overlap rows they lead to)
// is not chosen: the face falls back to paving and says why (submap_soundness.h).

#include <gtest/gtest.h>

#include <filesystem>

#include "iastudio/constraint_system.h"
#include "iastudio/model_io.h"
#include "iastudio/model_solve.h"
#include "support/test_solids.h"

using namespace iastudio;

namespace {
int fallbacks(const Model& m) {
  int n = 0;
  for (const Surface& s : m.surfaces()) {
    const SurfaceAnalysis a = analyzeSurface(m, s.id, nullptr);
    if (a.reason.find("submap rows cannot hold") == std::string::npos) continue;
    EXPECT_NE(a.scheme, Scheme::Submap) << "surface " << s.id;
    EXPECT_TRUE(a.labelsValid) << "surface " << s.id << ": only consistent labels are tried";
    ++n;
  }
  return n;
}
}  // namespace

// A U-shaped part with rounded edges, turned: its top's labels close in i-j space only if a
// curve had -1 intervals ("curve 4 + curve 5 + curve 9 + curve 10 = curve 12" against
// "curve 4 + curve 9 + curve 10 >= curve 12 + 1"). Swept automatically it was proved infeasible.
TEST(SubmapSoundness, AFaceWhoseSubmapRowsContradictFallsBackAndTheModelSolves) {
  const test::FeatureSolid solid = test::randomFeatureSolid(249);
  EXPECT_EQ(fallbacks(solid.model), 1);
  Settings settings;
  settings.sweeps[1].automatic = true;
  const ConstraintSystem s = buildConstraintSystem(solid.model, settings);
  const ModelSolution solution = solveModel(solid.model, s, 10);
  EXPECT_EQ(solution.result.status, SolveStatus::Optimal) << solution.result.explanation;
}

// A sound submap stays one: every submap face of the L-block (its caps) is kept.
TEST(SubmapSoundness, SoundSubmapsAreKept) {
  const Model m = test::extrudedProfile({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}}, {}, 2);
  int submaps = 0;
  for (const Surface& s : m.surfaces())
    submaps += analyzeSurface(m, s.id, nullptr).scheme == Scheme::Submap;
  EXPECT_EQ(submaps, 2);
  EXPECT_EQ(fallbacks(m), 0);
}

// OpenCASCADE's CrankArm (Debian's occt-misc data) was infeasible by rows like
// "surface 11 (submap, j): 0 = curve 16"; its faces now fall back and it solves.
TEST(SubmapSoundness, CrankArmSolvesWithItsUnsoundSubmapsPaved) {
  const std::string path = "/usr/share/opencascade/data/occ/CrankArm.brep";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (Debian's occt-misc)";
  const Model m = importModel(path);
  EXPECT_GE(fallbacks(m), 1);
  const ConstraintSystem s = buildConstraintSystem(m, Settings{});
  const ModelSolution solution = solveModel(m, s, 3);
  EXPECT_TRUE(solution.result.status == SolveStatus::Optimal ||
              solution.result.status == SolveStatus::Feasible)
      << solveStatusName(solution.result.status) << ": " << solution.result.explanation;
}
