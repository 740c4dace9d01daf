// Boxes refuted by the rows near their seeds alone (solve/local_refutation.h): never a box with
// a point, most of those without one, nothing beyond the neighbourhood; and the random draw whose
// proof the level search gave up before.

#include "solve/local_refutation.h"

#include <gtest/gtest.h>

#include <random>

#include "generators/problem_generators.h"
#include "iastudio/solver.h"
#include "support/search_enumeration.h"

using namespace iastudio;

namespace {

using Box = std::vector<std::pair<long, long>>;

SearchProblem inBox(SearchProblem p, const Box& box) {
  for (size_t k = 0; k < box.size(); ++k) p.vars[k].lo = box[k].first, p.vars[k].hi = box[k].second;
  return p;
}

}  // namespace

TEST(LocalRefutation, RefutesOnlyBoxesWithoutAPointAgainstEnumeration) {
  std::mt19937 rng(977);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int empty = 0, refuted = 0, withPoint = 0;
  for (int trial = 0; trial < 400; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    SearchProblem p;
    const int n = uniform(2, 6);
    for (int j = 0; j < n; ++j) {
      SearchVariable v;
      v.lo = 0, v.hi = uniform(2, 5);
      p.vars.push_back(v);
    }
    for (int r = uniform(1, 4); r > 0; --r)
      if (auto row = test::randomSearchRow(uniform, n, 3, -4, 10)) p.rows.push_back(*row);
    Box box;
    for (const SearchVariable& v : p.vars) {
      const long lo = uniform(0, static_cast<int>(v.hi)), hi = uniform(static_cast<int>(lo), 5);
      box.push_back({lo, hi});
    }
    std::vector<int> seeds{uniform(0, n - 1)};
    LocalRefutation local(p);
    const bool says = local.refuted(box, seeds, SearchLimits{});
    const bool hasPoint = test::enumerate(inBox(p, box)).has_value();
    if (hasPoint) {
      EXPECT_FALSE(says);
      ++withPoint;
    } else {
      ++empty;
      refuted += says;
    }
  }
  // A neighbourhood of 32 variables holds these problems whole: a box without a point is
  // refuted unless its seed's rows do not reach the contradiction.
  EXPECT_GT(withPoint, 100);
  EXPECT_GT(empty, 100);
  EXPECT_GT(refuted, empty * 3 / 4);
  std::cout << empty << " boxes without a point, " << refuted << " refuted; " << withPoint
            << " with one\n";
}

TEST(LocalRefutation, LooksOnlyNearItsSeeds) {
  // A chain x0 <= x1 <= ... <= x1999: a box asking x0 >= 50 and x5 <= 10 is refuted from x0;
  // one asking x1999 <= 10 instead is just as empty, but its contradiction lies beyond every
  // neighbourhood of x0.
  SearchProblem p;
  const int n = 2000;
  for (int k = 0; k < n; ++k) p.vars.push_back({0, 100, -1, {}});
  for (int k = 0; k + 1 < n; ++k) p.rows.push_back({{{k, 1}, {k + 1, -1}}, -kOpenRow, 0, false, 0});
  LocalRefutation local(p);
  Box box(n, {0, 100});
  box[0] = {50, 100};
  Box nearBox = box, farBox = box;
  nearBox[5] = {0, 10};
  farBox[n - 1] = {0, 10};
  EXPECT_TRUE(local.refuted(nearBox, {0}, SearchLimits{}));
  EXPECT_FALSE(local.refuted(farBox, {0}, SearchLimits{}));
  Box endBox(n, {0, 100});  // the same contradiction at the chain's other end
  endBox[n - 6] = {50, 100}, endBox[n - 1] = {0, 10};
  EXPECT_TRUE(local.refuted(endBox, {n - 1}, SearchLimits{}));
  EXPECT_FALSE(local.refuted(endBox, {0}, SearchLimits{}));
  EXPECT_FALSE(local.refuted(box, {0}, SearchLimits{}));     // it has a point
  EXPECT_FALSE(local.refuted(nearBox, {}, SearchLimits{}));  // no seed: nowhere to look
}

TEST(LocalRefutation, TheLevelSearchProvesARandomDrawItGaveUpOnBefore) {
  // random-general-local-300-1076 (bench/generators): a box near the optimum that neither a dive
  // of 20,000 nodes, nor the relaxation's neighbourhood, nor lp_solve decided, so the level
  // search stopped its proof there (feasible-not-proved-optimal after 3.4 s); the rows near the
  // capped curves refute it.
  bench::RandomShape shape;
  shape.variables = 300, shape.unitCoefficients = false, shape.local = true, shape.seed = 1076;
  const bench::GeneratedProblem g = bench::randomProblem(shape);
  SolveOptions options;
  options.timeLimitSeconds = 60;
  const SolveResult r = solveProblem(g.problem, options);
  EXPECT_EQ(r.status, SolveStatus::Optimal) << r.explanation;
}
