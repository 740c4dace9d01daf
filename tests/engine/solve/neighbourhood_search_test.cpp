// Improvement by exact search on neighbourhoods (solve/neighbourhood_search.h): from the worst
// point of small random problems it must reach the lexicographic optimum that enumeration finds
// (a problem this small fits in one neighbourhood, so a point no neighbourhood improves is
// optimal), keeping every row on the way; from the optimum it must not move. A caller's stall
// check sees the stalled points and can end the search.

#include "solve/neighbourhood_search.h"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <random>
#include <utility>

#include "iastudio/ratio.h"
#include "solve/lexicographic_search.h"

using namespace iastudio;

namespace {

struct Enumerated {
  std::vector<long> best, worst;  ///< lexicographically smallest and largest points
  long points = 0;
};

std::optional<Enumerated> enumerate(const SearchProblem& p) {
  Enumerated out;
  std::vector<double> bestRatios, worstRatios;
  std::vector<long> x(p.vars.size());
  std::function<void(size_t)> visit = [&](size_t k) {
    if (k == x.size()) {
      if (!satisfies(p, x)) return;
      const std::vector<double> f = problemRatios(p, x);
      if (out.points++ == 0 || compareRatioVectors(f, bestRatios) < 0) out.best = x, bestRatios = f;
      if (out.points == 1 || compareRatioVectors(f, worstRatios) > 0)
        out.worst = x, worstRatios = f;
      return;
    }
    for (long v = p.vars[k].lo; v <= p.vars[k].hi; ++v) {
      if (p.vars[k].parity >= 0 && (v & 1L) != p.vars[k].parity) continue;
      x[k] = v;
      visit(k + 1);
    }
  };
  visit(0);
  if (out.points == 0) return std::nullopt;
  return out;
}

SearchProblem randomProblem(std::mt19937& rng) {
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  SearchProblem p;
  const int n = uniform(2, 7);
  for (int j = 0; j < n; ++j) {
    SearchVariable v;
    v.lo = uniform(1, 3);
    v.hi = v.lo + uniform(1, n <= 5 ? 6 : 3);
    if (uniform(0, 5) > 0) v.goals.push_back({uniform(4, 40) / 4.0, 1, 0});
    if (uniform(0, 7) == 0) v.goals.push_back({uniform(4, 40) / 4.0, -1, 12});  // a class
    p.vars.push_back(v);
  }
  for (int r = uniform(1, 4); r > 0; --r) {
    SearchRow row;
    std::vector<int> columns(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) columns[static_cast<size_t>(j)] = j;
    std::shuffle(columns.begin(), columns.end(), rng);
    columns.resize(static_cast<size_t>(uniform(2, std::min(5, n))));
    std::sort(columns.begin(), columns.end());
    long sum = 0;
    for (int j : columns) {
      const long a = uniform(0, 4) == 0 ? 2 : (uniform(0, 1) ? 1 : -1);
      row.terms.push_back({j, a});
      sum += a * p.vars[static_cast<size_t>(j)].lo;
    }
    switch (uniform(0, 3)) {
      case 0:
        row.lo = row.hi = sum + uniform(0, 3);
        break;
      case 1:
        row.hi = sum + uniform(0, 4);
        break;
      case 2:
        row.lo = sum + uniform(0, 3);
        break;
      default:
        row.even = true, row.residue = uniform(0, 1), row.lo = sum;
        break;
    }
    p.rows.push_back(row);
  }
  return p;
}

/// A chain of T-junctions x_k = x_{k+1} + y_k over n variables with random goals, long enough
/// that the search has work to do, and a point of it far from the goals.
std::pair<SearchProblem, std::vector<long>> tJunctionChain(int n, unsigned seed) {
  std::mt19937 rng(seed);
  SearchProblem p;
  for (int k = 0; k < n; ++k) {
    SearchVariable v;
    v.lo = 1, v.hi = 1000;
    v.goals.push_back({std::uniform_int_distribution<int>(8, 80)(rng) / 4.0, 1, 0});
    p.vars.push_back(v);
  }
  for (int k = 0; k + 2 < n; k += 2)
    p.rows.push_back({{{k, 1}, {k + 1, -1}, {k + 2, -1}}, 0, 0, false, 0});
  std::vector<long> x(static_cast<size_t>(n), 1);
  for (int k = n - 2; k >= 0; k -= 2)
    x[static_cast<size_t>(k)] = k + 2 < n ? x[static_cast<size_t>(k + 2)] + 1 : 1;
  return {p, x};
}

}  // namespace

TEST(NeighbourhoodSearch, FromTheWorstPointOfSmallProblemsItReachesTheOptimum) {
  std::mt19937 rng(4711);
  int solved = 0, improved = 0;
  for (int trial = 0; trial < 400; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const SearchProblem p = randomProblem(rng);
    const auto all = enumerate(p);
    if (!all) continue;
    ++solved;
    std::vector<long> x = all->worst;
    const NeighbourhoodStats stats = improveByNeighbourhoods(p, x, SearchLimits{});
    ASSERT_TRUE(satisfies(p, x));
    EXPECT_EQ(compareRatioVectors(problemRatios(p, x), problemRatios(p, all->best)), 0);
    improved += stats.moves > 0;
    // From the optimum nothing is better: no move.
    std::vector<long> y = all->best;
    EXPECT_EQ(improveByNeighbourhoods(p, y, SearchLimits{}).moves, 0);
    EXPECT_EQ(y, all->best);
  }
  EXPECT_GT(solved, 150);
  EXPECT_GT(improved, 100);
  std::cout << solved << " feasible problems, " << improved << " improved from their worst point\n";
}

TEST(NeighbourhoodSearch, AnInterruptStopsItWithAPointThatKeepsTheRows) {
  const auto [p, x] = tJunctionChain(400, 99);
  ASSERT_TRUE(satisfies(p, x));
  std::atomic<bool> stop{true};
  SearchLimits limits;
  limits.interrupt = &stop;
  std::vector<long> y = x;
  EXPECT_EQ(improveByNeighbourhoods(p, y, limits).moves, 0);
  EXPECT_EQ(y, x);
  stop = false;
  const NeighbourhoodStats stats = improveByNeighbourhoods(p, y, limits);
  EXPECT_GT(stats.moves, 0);
  EXPECT_TRUE(satisfies(p, y));
  EXPECT_LT(compareRatioVectors(problemRatios(p, y), problemRatios(p, x)), 0);
}

TEST(NeighbourhoodSearch, AStallCheckSeesEachStalledPointAndItsYesEndsTheSearch) {
  const auto [p, start] = tJunctionChain(200, 7);
  ASSERT_TRUE(satisfies(p, start));

  // Without a check the search runs to a point no neighbourhood improves.
  std::vector<long> full = start;
  const NeighbourhoodStats alone = improveByNeighbourhoods(p, full, SearchLimits{});
  ASSERT_GT(alone.moves, 0);

  // A check that declines sees points that keep the rows and are no worse than the start, and
  // leaves the search's result as it was.
  int seen = 0;
  std::vector<long> declined = start;
  const NeighbourhoodStats checked =
      improveByNeighbourhoods(p, declined, SearchLimits{}, [&](const std::vector<long>& x) {
        ++seen;
        EXPECT_TRUE(satisfies(p, x));
        EXPECT_LE(compareRatioVectors(problemRatios(p, x), problemRatios(p, start)), 0);
        return false;
      });
  EXPECT_GT(seen, 0);
  EXPECT_EQ(checked.moves, alone.moves);
  EXPECT_EQ(declined, full);

  // A check that says yes at once ends the search there: fewer neighbourhoods searched.
  std::vector<long> stopped = start;
  const NeighbourhoodStats early = improveByNeighbourhoods(
      p, stopped, SearchLimits{}, [](const std::vector<long>&) { return true; });
  EXPECT_LT(early.attempts, alone.attempts);
  EXPECT_TRUE(satisfies(p, stopped));
}
