// Boxes decided by the rows near their seeds alone (solve/local_box_search.h): refuted, never a
// box with a point, most of those without one, nothing beyond the neighbourhood; points near a
// given one, always in the box and keeping every row; and the random draw whose proof the level
// search gave up before.

#include "solve/local_box_search.h"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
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

TEST(LocalBoxSearch, RefutesOnlyBoxesWithoutAPointAgainstEnumeration) {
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
    LocalBoxSearch local(p);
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

TEST(LocalBoxSearch, LooksOnlyNearItsSeeds) {
  // A chain x0 <= x1 <= ... <= x1999: a box asking x0 >= 50 and x5 <= 10 is refuted from x0;
  // one asking x1999 <= 10 instead is just as empty, but its contradiction lies beyond every
  // neighbourhood of x0.
  SearchProblem p;
  const int n = 2000;
  for (int k = 0; k < n; ++k) p.vars.push_back({0, 100, -1, {}});
  for (int k = 0; k + 1 < n; ++k) p.rows.push_back({{{k, 1}, {k + 1, -1}}, -kOpenRow, 0, false, 0});
  LocalBoxSearch local(p);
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

TEST(LocalBoxSearch, PointsNearAGivenOneKeepEveryRowAndTheBoxAgainstEnumeration) {
  // Random problems with a point x; a box around another point y of the problem, with x's
  // values outside it as the seeds. A point found is in the box and keeps every row; and where
  // the whole problem is one neighbourhood, one is found whenever the box has any.
  std::mt19937 rng(5150);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int found = 0, boxes = 0;
  for (int trial = 0; trial < 400; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    SearchProblem p;
    const int n = uniform(2, 6);
    for (int j = 0; j < n; ++j) p.vars.push_back({0, uniform(2, 5), -1, {}});
    for (int r = uniform(1, 4); r > 0; --r)
      if (auto row = test::randomSearchRow(uniform, n, 3, -4, 10)) p.rows.push_back(*row);
    std::vector<std::vector<long>> points;  // every point of the problem
    std::vector<long> z(static_cast<size_t>(n));
    std::function<void(int)> walk = [&](int j) {
      if (j == n) {
        if (satisfies(p, z)) points.push_back(z);
        return;
      }
      for (long v = 0; v <= p.vars[static_cast<size_t>(j)].hi; ++v)
        z[static_cast<size_t>(j)] = v, walk(j + 1);
    };
    walk(0);
    if (points.size() < 2) continue;
    const std::vector<long>& x = points[static_cast<size_t>(uniform(0, 1000)) % points.size()];
    const std::vector<long>& y = points[static_cast<size_t>(uniform(0, 1000)) % points.size()];
    Box box;
    std::vector<int> seeds;
    for (int j = 0; j < n; ++j) {
      const long v = y[static_cast<size_t>(j)];
      box.push_back({std::max(0L, v - uniform(0, 1)), v + uniform(0, 1)});
      if (x[static_cast<size_t>(j)] < box.back().first ||
          x[static_cast<size_t>(j)] > box.back().second)
        seeds.push_back(j);
    }
    if (seeds.empty()) continue;
    ++boxes;
    LocalBoxSearch local(p);
    const std::optional<std::vector<long>> got = local.pointNear(box, seeds, x, SearchLimits{});
    if (!got) continue;
    ++found;
    EXPECT_TRUE(satisfies(p, *got));
    for (int j = 0; j < n; ++j) {
      EXPECT_GE((*got)[static_cast<size_t>(j)], box[static_cast<size_t>(j)].first);
      EXPECT_LE((*got)[static_cast<size_t>(j)], box[static_cast<size_t>(j)].second);
    }
  }
  // y is in every box: where the seeds' rows reach every variable, a point is found.
  EXPECT_GT(boxes, 150);
  EXPECT_GT(found, boxes * 3 / 4);
  std::cout << boxes << " boxes, " << found << " points found near x\n";
}

TEST(LocalBoxSearch, APointNearMovesOnlyTheNeighbourhood) {
  // x0 = x1 = ... along a chain of 2,000 equalities broken into two halves by a row that lets
  // the first half differ from the second: asking x0 to move moves the first half only.
  SearchProblem p;
  const int n = 2000;
  for (int k = 0; k < n; ++k) p.vars.push_back({0, 100, -1, {}});
  for (int k = 0; k + 1 < n; ++k)
    if (k != 10) p.rows.push_back({{{k, 1}, {k + 1, -1}}, 0, 0, false, 0});
  const std::vector<long> x(n, 5);
  Box box(n, {0, 100});
  box[0] = {7, 7};
  LocalBoxSearch local(p);
  const std::optional<std::vector<long>> got = local.pointNear(box, {0}, x, SearchLimits{});
  ASSERT_TRUE(got.has_value());
  EXPECT_TRUE(satisfies(p, *got));
  for (int k = 0; k <= 10; ++k) EXPECT_EQ((*got)[static_cast<size_t>(k)], 7) << k;
  for (int k = 11; k < n; ++k) EXPECT_EQ((*got)[static_cast<size_t>(k)], 5) << k;
  // The whole chain joined: the far end cannot follow within any neighbourhood.
  p.rows.push_back({{{10, 1}, {11, -1}}, 0, 0, false, 0});
  LocalBoxSearch joined(p);
  EXPECT_FALSE(joined.pointNear(box, {0}, x, SearchLimits{}).has_value());
}

TEST(LocalBoxSearch, TheLevelSearchProvesARandomDrawItGaveUpOnBefore) {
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
