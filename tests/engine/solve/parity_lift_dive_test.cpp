// The dive and the local search on the parity lift (solve/parity_lift_dive.h) on generated
// assemblies.

#include "solve/parity_lift_dive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/problem_generators.h"
#include "solve/goal_ratios.h"
#include "solve/presolve.h"
#include "solve/relaxation_point.h"
#include "solve/row_components.h"

using namespace iastudio;

TEST(ParityLiftDive, GeneratedAssembliesWithNoCurvePinnedGetAPointOfTheirPavedParts) {
  // Assemblies of 30 blocks in 3 layers, no curve fixed or bounded: every part with a paved
  // face gets a point from the lift alone (no relaxation), which keeps every row and parity.
  int parts = 0;
  for (uint32_t seed = 61; seed < 64; ++seed) {
    bench::AssemblyShape shape;
    shape.blocksPerLayer = 30, shape.layers = 3, shape.seed = seed;
    shape.fixed = shape.bounded = 0;
    const Presolved pre = presolve(bench::assemblyProblem(shape).problem);
    ASSERT_FALSE(pre.infeasible);
    for (const RowComponent& part : rowComponents(pre.problem)) {
      const SearchProblem& p = part.problem;
      if (std::none_of(p.rows.begin(), p.rows.end(), [](const SearchRow& r) { return r.even; }))
        continue;
      std::vector<long> reference;
      for (const SearchVariable& v : p.vars) reference.push_back(bestValue(v, v.lo, v.hi, -1));
      const ParityLiftDive::Outcome out =
          ParityLiftDive(p).dive(INFINITY, reference, nullptr, SearchLimits{}, 1);
      EXPECT_FALSE(out.refuted);
      ASSERT_TRUE(out.x.has_value()) << "seed " << seed << ", " << p.vars.size() << " variables";
      EXPECT_TRUE(satisfies(p, *out.x));
      ++parts;
    }
  }
  EXPECT_GE(parts, 3);
}

TEST(ParityLiftDive, TheLocalSearchFromARoundedRelaxationKeepsEveryRowAndParity) {
  // Mapped assemblies of 120 blocks in 6 layers with holes (their blind holes' paved discs and
  // the faces they open are the only parity rows) and pinned curves: from the relaxation's point,
  // rounded, the local search over the rows without their parities and then over the lift of
  // its point finds a point of each large part within 2 steps a variable (plus 2,000), which
  // keeps every row and parity.
  int parts = 0;
  for (uint32_t seed = 17; seed < 19; ++seed) {
    bench::AssemblyShape shape;
    shape.blocksPerLayer = 120, shape.layers = 6, shape.seed = seed;
    shape.paved = 0;
    const Presolved pre = presolve(bench::assemblyProblem(shape).problem);
    ASSERT_FALSE(pre.infeasible);
    for (const RowComponent& part : rowComponents(pre.problem)) {
      const SearchProblem& p = part.problem;
      if (p.vars.size() < 1000) continue;
      ASSERT_TRUE(
          std::any_of(p.rows.begin(), p.rows.end(), [](const SearchRow& r) { return r.even; }));
      RelaxationPoint relaxation(p);
      ASSERT_TRUE(relaxation.ready());
      const std::vector<double> x = relaxation.solve(INFINITY, SearchLimits{});
      ASSERT_EQ(x.size(), p.vars.size());
      std::vector<long> rounded;
      for (double v : x) rounded.push_back(std::lround(v));
      SearchLimits steps;
      steps.nodes = 2000 + 2 * static_cast<long>(p.vars.size());
      ParityLiftDive lift(p);
      const ParityLiftDive::Outcome out = lift.jump(INFINITY, rounded, steps);
      EXPECT_FALSE(out.refuted);
      ASSERT_TRUE(out.x.has_value()) << "seed " << seed << ", " << p.vars.size() << " variables";
      EXPECT_TRUE(satisfies(p, *out.x));
      ++parts;
    }
  }
  EXPECT_GE(parts, 2);
}
