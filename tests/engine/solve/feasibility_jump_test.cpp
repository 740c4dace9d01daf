// The local search for a first point (solve/feasibility_jump.h): every point it returns keeps
// every row, and it finds points where the chronological dive thrashes.

#include "solve/feasibility_jump.h"

#include <gtest/gtest.h>

#include <random>

#include "generators/problem_generators.h"
#include "solve/feasibility_dive.h"
#include "solve/goal_ratios.h"
#include "solve/presolve.h"

using namespace iastudio;

namespace {

/// A random problem over `n` variables with a planted point: 1-4 rows of 2-5 terms
/// (coefficients -2..2), each an equality, a range or a parity row that the planted point keeps.
SearchProblem plantedProblem(std::mt19937& rng, int n) {
  SearchProblem p;
  std::uniform_int_distribution<long> value(1, 12), coefficient(-2, 2), extra(0, 3);
  std::vector<long> planted;
  for (int k = 0; k < n; ++k) {
    SearchVariable v;
    planted.push_back(value(rng));
    v.lo = 1, v.hi = planted.back() + extra(rng) * 4;
    v.goals.push_back({static_cast<double>(value(rng)), 1, 0});
    p.vars.push_back(v);
  }
  const int rows = std::uniform_int_distribution<int>(1, 4)(rng);
  for (int r = 0; r < rows; ++r) {
    SearchRow row;
    std::vector<char> used(static_cast<size_t>(n), 0);
    const int terms = std::uniform_int_distribution<int>(2, std::min(5, n))(rng);
    long sum = 0;
    while (static_cast<int>(row.terms.size()) < terms) {
      const int k = std::uniform_int_distribution<int>(0, n - 1)(rng);
      const long a = coefficient(rng);
      if (used[static_cast<size_t>(k)] || a == 0) continue;
      used[static_cast<size_t>(k)] = 1;
      row.terms.push_back({k, a});
      sum += a * planted[static_cast<size_t>(k)];
    }
    switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
      case 0:
        row.lo = row.hi = sum;
        break;
      case 1:
        row.lo = sum - extra(rng), row.hi = sum + extra(rng);
        break;
      default:
        row.even = true, row.residue = static_cast<int>(sum & 1L), row.lo = sum - 6;
    }
    p.rows.push_back(row);
  }
  return p;
}

/// Each variable at its best value, each parity row's helper at what that asks (the solver's
/// start).
std::vector<long> idealStart(const SearchProblem& p) {
  std::vector<long> x;
  for (const SearchVariable& v : p.vars) x.push_back(bestValue(v, v.lo, v.hi, v.parity));
  return extendPoint(p, x);
}

}  // namespace

TEST(FeasibilityJump, EveryPointItReturnsKeepsEveryRowAndItFindsMostPlantedOnes) {
  std::mt19937 rng(5);
  int planted = 0, found = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const SearchProblem p = plantedProblem(rng, std::uniform_int_distribution<int>(2, 8)(rng));
    const Eliminated e = eliminateEqualities(p, false, 64);
    if (e.infeasible) continue;  // elimination may not see a planted point's helper values
    ++planted;
    SearchLimits limits;
    limits.nodes = 20000;
    const JumpResult r = feasibilityJump(e, idealStart(p), INFINITY, limits);
    if (!r.point) continue;
    ++found;
    EXPECT_TRUE(satisfies(p, *r.point)) << "trial " << trial;
  }
  EXPECT_GT(planted, 350);
  // Local search proves nothing and may miss; on these small problems it seldom does.
  EXPECT_GE(found, planted * 9 / 10) << found << " of " << planted;
}

TEST(FeasibilityJump, FindsAPointOfALargeAssemblyWhereTheDiveThrashes) {
  // The generated 250 x 8 assembly presolves to one part of 6,821 classes and 7,435 rows, where
  // a dive of 3,000 nodes finds no point (its contradictions show some 200 decisions after
  // their cause); the local search finds one.
  const Presolved pre = presolve(bench::assemblyProblem(250, 8, 18));
  ASSERT_FALSE(pre.infeasible);
  const Eliminated e = eliminateEqualities(pre.problem, false, 64);
  SearchLimits limits;
  limits.nodes = 200000;
  const JumpResult r = feasibilityJump(e, idealStart(pre.problem), INFINITY, limits);
  ASSERT_TRUE(r.point) << r.violatedRows << " rows violated after " << r.moves << " moves";
  EXPECT_TRUE(satisfies(pre.problem, *r.point));

  SearchLimits dive;
  dive.nodes = 3000;
  EXPECT_FALSE(feasibilityDive(pre.problem, dive).best);
}
