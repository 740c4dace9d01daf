// Incremental re-solve: components an edit did not touch are reused, the edited one is solved
// again, and the answer is always the one a fresh solve gives.

#include <gtest/gtest.h>

#include "iastudio/solve_cache.h"
#include "iastudio/solver.h"

using namespace iastudio;

namespace {

/// Ten independent parts, each "a + b = c" with goals that disagree with the row.
Problem tenParts() {
  Problem p;
  for (int i = 0; i < 10; ++i) {
    for (double goal : {i + 2.0, i + 3.0, 2.5 * i + 1}) {
      ProblemVariable v;
      v.lo = 1;
      v.hi = 100;
      v.goal = goal;
      v.name = "x" + std::to_string(p.variables.size());
      p.variables.push_back(v);
    }
    ProblemRow r;
    r.terms = {{3 * i, 1}, {3 * i + 1, 1}, {3 * i + 2, -1}};
    r.name = "row " + std::to_string(i);
    p.rows.push_back(r);
  }
  return p;
}

SolveOptions cached(SolveCache& cache) {
  SolveOptions o;
  o.cache = &cache;
  return o;
}

}  // namespace

TEST(SolveCache, OnlyTheEditedComponentIsSolvedAgain) {
  SolveCache cache;
  Problem p = tenParts();
  const SolveResult first = solveProblem(p, cached(cache));
  ASSERT_EQ(first.status, SolveStatus::Optimal);
  EXPECT_EQ(first.components, 10);
  EXPECT_EQ(first.componentsReused, 0);
  EXPECT_EQ(cache.size(), 10u);
  EXPECT_EQ(solveProblem(p, cached(cache)).componentsReused, 10);

  // A goal edit in part 1 and a bound in part 2 that moves its optimum.
  p.variables[4].goal = 40;
  p.variables[8].hi = 3;
  const SolveResult edited = solveProblem(p, cached(cache));
  const SolveResult fresh = solveProblem(p);
  EXPECT_EQ(edited.componentsReused, 8);
  ASSERT_EQ(edited.status, SolveStatus::Optimal);
  EXPECT_EQ(edited.x, fresh.x);
  EXPECT_NE(edited.x, first.x);
  EXPECT_LE(edited.x[8], 3);
  EXPECT_EQ(compareRatioVectors(edited.ratios, fresh.ratios), 0);

  // Names are not part of a component's data; a changed right-hand side is.
  p.rows[3].name = "renamed";
  EXPECT_EQ(solveProblem(p, cached(cache)).componentsReused, 10);
  p.rows[3].rhs = 2;
  const SolveResult shifted = solveProblem(p, cached(cache));
  EXPECT_EQ(shifted.componentsReused, 9);
  EXPECT_EQ(shifted.x, solveProblem(p).x);
  EXPECT_EQ(shifted.x[9] + shifted.x[10] - shifted.x[11], 2);
}

TEST(SolveCache, InfeasiblePartsAreNeverKept) {
  SolveCache cache;
  Problem p = tenParts();
  p.variables[0].hi = 1;
  p.variables[1].hi = 1;
  p.variables[2].lo = 5;  // 1 + 1 = c >= 5: no solution
  const SolveResult r = solveProblem(p, cached(cache));
  EXPECT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_EQ(cache.size(), 9u);
  EXPECT_EQ(solveProblem(p, cached(cache)).status, SolveStatus::Infeasible);
}
