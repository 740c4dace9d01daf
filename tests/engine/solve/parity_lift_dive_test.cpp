// The dive on the parity lift (solve/parity_lift_dive.h) on generated assemblies.

#include "solve/parity_lift_dive.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "generators/problem_generators.h"
#include "solve/goal_ratios.h"
#include "solve/presolve.h"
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
