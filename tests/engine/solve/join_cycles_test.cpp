// Improving cycles of a T-join cancelled (engine/src/solve/join_cycles.cpp): agreement with
// every T-join enumerated on 500 seeded random graphs, ties among the ratios included, and an
// interrupted search.

#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <random>

#include "iastudio/ratio.h"
#include "solve/join_cycles.h"

using namespace iastudio;

namespace {

std::vector<double> ratiosOf(const std::vector<JoinEdge>& edges, const std::vector<char>& moves) {
  std::vector<double> f;
  for (size_t k = 0; k < edges.size(); ++k) {
    const std::vector<double>& at = moves[k] ? edges[k].move : edges[k].stay;
    f.insert(f.end(), at.begin(), at.end());
  }
  return sortedDecreasing(std::move(f));
}

/// Per row node (every node but the last, the free one): the parity of its moved edges.
std::vector<int> oddNodes(const std::vector<JoinEdge>& edges, const std::vector<char>& moves,
                          size_t nodes) {
  std::vector<int> odd(nodes, 0);
  for (size_t k = 0; k < edges.size(); ++k)
    if (moves[k])
      odd[static_cast<size_t>(edges[k].a)] ^= 1, odd[static_cast<size_t>(edges[k].b)] ^= 1;
  odd.pop_back();
  return odd;
}

struct Case {
  std::vector<JoinEdge> edges;
  size_t nodes = 0;
  std::vector<char> moves;
};

/// A random multigraph over a few rows and the free node; each edge's ratios drawn from a short
/// list half the time (so values tie across edges), moving never better than staying.
Case randomCase(std::mt19937& rng) {
  Case c;
  c.nodes = std::uniform_int_distribution<size_t>(2, 6)(rng) + 1;
  const int edges = std::uniform_int_distribution<int>(1, 12)(rng);
  std::uniform_int_distribution<int> node(0, static_cast<int>(c.nodes) - 1);
  std::uniform_real_distribution<double> uniform(1.0, 3.0);
  std::uniform_int_distribution<int> coin(0, 1), grid(0, 8), goals(1, 2);
  auto value = [&] { return coin(rng) ? 1.0 + 0.25 * grid(rng) : uniform(rng); };
  for (int k = 0; k < edges; ++k) {
    JoinEdge e;
    e.a = node(rng);
    do e.b = node(rng);
    while (e.b == e.a);
    const int members = goals(rng);
    for (int g = 0; g < members; ++g) {
      const double stay = value();
      e.stay.push_back(stay);
      e.move.push_back(coin(rng) ? stay + 0.25 * (1 + grid(rng)) : stay + uniform(rng));
    }
    c.edges.push_back(std::move(e));
    c.moves.push_back(static_cast<char>(coin(rng)));
  }
  return c;
}

}  // namespace

TEST(JoinCycles, AgreesWithEveryJoinEnumeratedOn500RandomGraphs) {
  std::mt19937 rng(20261224);
  int optimal = 0, settled = 0, improved = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE(trial);
    Case c = randomCase(rng);
    const std::vector<int> wanted = oddNodes(c.edges, c.moves, c.nodes);
    const std::vector<double> start = ratiosOf(c.edges, c.moves);
    // The best of every join with the same odd rows.
    std::optional<std::vector<double>> best;
    const size_t m = c.edges.size();
    for (unsigned mask = 0; mask < (1U << m); ++mask) {
      std::vector<char> s(m);
      for (size_t k = 0; k < m; ++k) s[k] = static_cast<char>((mask >> k) & 1U);
      if (oddNodes(c.edges, s, c.nodes) != wanted) continue;
      const std::vector<double> f = ratiosOf(c.edges, s);
      if (!best || compareRatioVectors(f, *best) < 0) best = f;
    }
    ASSERT_TRUE(best);
    const JoinCycles result = cancelImprovingCycles(c.edges, c.nodes, c.moves, {});
    ASSERT_NE(result, JoinCycles::Stopped);
    EXPECT_EQ(oddNodes(c.edges, c.moves, c.nodes), wanted);  // still a join of the same rows
    const std::vector<double> after = ratiosOf(c.edges, c.moves);
    EXPECT_LE(compareRatioVectors(after, start), 0);
    if (compareRatioVectors(after, start) < 0) ++improved;
    if (result == JoinCycles::Optimal) {
      ++optimal;
      EXPECT_EQ(compareRatioVectors(after, *best), 0);
    } else {
      ++settled;
    }
  }
  std::cout << "optimal " << optimal << ", settled by ties " << settled << ", improved " << improved
            << " of 500\n";
  // Both outcomes are exercised, and most draws are proved.
  EXPECT_GT(optimal, 250);
  EXPECT_GT(settled, 10);
  EXPECT_GT(improved, 100);
}

TEST(JoinCycles, AnInterruptStopsTheSearchWithAJoinOfTheSameRows) {
  // A triangle whose moved edge is dearer than the other two together: one cycle improves it.
  std::vector<JoinEdge> edges(3);
  edges[0] = {0, 1, {1.0}, {3.0}};
  edges[1] = {1, 2, {1.0}, {1.5}};
  edges[2] = {2, 0, {1.0}, {1.5}};
  std::vector<char> moves{1, 0, 0};
  std::atomic<bool> interrupt{true};
  SearchLimits limits;
  limits.interrupt = &interrupt;
  EXPECT_EQ(cancelImprovingCycles(edges, 4, moves, limits), JoinCycles::Stopped);
  EXPECT_EQ(moves, (std::vector<char>{1, 0, 0}));
  interrupt = false;
  EXPECT_EQ(cancelImprovingCycles(edges, 4, moves, limits), JoinCycles::Optimal);
  EXPECT_EQ(moves, (std::vector<char>{0, 1, 1}));
}
