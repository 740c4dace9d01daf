// The propagating dive (solve/feasibility_dive.h): its pause, where a caller tries another way
// to a point part way through a dive and the dive goes on where it was; its points and its
// exhausted trees against enumeration.

#include "solve/feasibility_dive.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/search_enumeration.h"
#include "support/search_variables.h"

using namespace iastudio;

namespace {

// Twenty variables with goals under one loose row: propagation decides none of them, so the
// dive takes one node per variable.
SearchProblem twentyFree() {
  SearchProblem p;
  SearchRow sum;
  for (int k = 0; k < 20; ++k) {
    p.vars.push_back(test::withGoal(2 + k % 5, 1, 30));
    sum.terms.push_back({k, 1});
  }
  sum.lo = 20, sum.hi = kOpenRow;
  p.rows.push_back(sum);
  return p;
}

}  // namespace

TEST(FeasibilityDive, APauseIsCalledOnceAndEitherStopsTheDiveOrLetsItGoOn) {
  const Eliminated reduced = eliminateEqualities(twentyFree());
  const SearchResult plain = feasibilityDive(reduced, INFINITY, SearchLimits{});
  ASSERT_TRUE(plain.best.has_value());
  ASSERT_GT(plain.nodes, 5);
  int calls = 0;
  const DivePause goOn{5, [&] { return ++calls, false; }};
  const SearchResult resumed = feasibilityDive(reduced, INFINITY, SearchLimits{}, nullptr, &goOn);
  EXPECT_EQ(calls, 1);
  ASSERT_TRUE(resumed.best.has_value());
  EXPECT_EQ(*resumed.best, *plain.best);
  EXPECT_EQ(resumed.nodes, plain.nodes);
  const DivePause stop{5, [&] { return ++calls, true; }};
  const SearchResult stopped = feasibilityDive(reduced, INFINITY, SearchLimits{}, nullptr, &stop);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(stopped.status, SearchStatus::Stopped);
  EXPECT_FALSE(stopped.best.has_value());
  // A pause beyond the dive's length is never called.
  const DivePause late{plain.nodes + 1, [&] { return ++calls, true; }};
  EXPECT_TRUE(feasibilityDive(reduced, INFINITY, SearchLimits{}, nullptr, &late).best.has_value());
  EXPECT_EQ(calls, 2);
}

// The dive keeps, per class of variables, only those still undecided while it goes deeper, and
// makes the lists again after an undo (a failed choice, a backtrack, a restart). It starts from
// a new propagator, or from one the caller keeps, which it must leave as it found it. A variable
// dropped there as fixed and freed again by the undo must be decided again: otherwise the dive
// would return its lower bound as a value and a point that breaks rows. On random problems
// whose dives backtrack: every point keeps every row, every exhausted tree is a problem with no
// point, and where one exists the dive finds it.
TEST(FeasibilityDive, AfterBacktracksItsPointsHoldAndItsExhaustedTreesHaveNoPoint) {
  std::mt19937 rng(20261224);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int backtracked = 0, refuted = 0, found = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    SearchProblem p;
    const int n = uniform(4, 5);
    for (int k = 0; k < n; ++k) {
      SearchVariable v = test::withGoal(uniform(1, 8), uniform(0, 1), uniform(5, 7));
      if (uniform(0, 4) == 0) v.goals.clear();  // a helper without a goal
      p.vars.push_back(v);
    }
    // Equalities with coefficients 2 to 5 over most of the variables: bounds propagation sees
    // little of what they exclude, so dives choose, fail deeper and take choices back.
    for (int k = 0; k < 2; ++k) {
      SearchRow row;
      for (int j = 0; j < n; ++j)
        if (uniform(0, 3) > 0) row.terms.push_back({j, uniform(2, 5) * (uniform(0, 3) ? 1 : -1)});
      if (row.terms.size() < 2) continue;
      row.lo = row.hi = uniform(0, 30);
      p.rows.push_back(row);
    }
    if (auto row = test::randomSearchRow(uniform, n, 3, -4, 14)) p.rows.push_back(*row);
    const std::optional<test::Enumerated> points = test::enumerate(p);
    const Eliminated reduced = eliminateEqualities(p, true);
    std::vector<long> hints(p.vars.size());
    for (long& h : hints) h = uniform(0, 7);
    const SearchResult r = feasibilityDive(reduced, INFINITY, SearchLimits{}, &hints);
    ASSERT_NE(r.status, SearchStatus::Stopped) << "trial " << trial;
    // From a propagator the caller keeps (at its propagated root): the same dive, and the
    // propagator as it was afterwards.
    Propagator kept(reduced.problem);
    kept.queueAll();
    if (!reduced.infeasible && kept.propagate()) {
      std::vector<std::pair<long, long>> before;
      for (size_t k = 0; k < kept.size(); ++k)
        before.push_back({kept.lo(static_cast<int>(k)), kept.hi(static_cast<int>(k))});
      const SearchResult warm = feasibilityDive(reduced, kept, SearchLimits{}, &hints);
      ASSERT_EQ(warm.status, r.status) << "trial " << trial;
      ASSERT_EQ(warm.nodes, r.nodes) << "trial " << trial;
      ASSERT_EQ(warm.best, r.best) << "trial " << trial;
      for (size_t k = 0; k < kept.size(); ++k)
        ASSERT_EQ(before[k],
                  std::make_pair(kept.lo(static_cast<int>(k)), kept.hi(static_cast<int>(k))))
            << "trial " << trial;
    }
    // A dive that decides each variable once takes a node per variable and one more; a refuted
    // one that chose anything took choices back.
    if (r.best ? r.nodes > static_cast<long>(reduced.problem.vars.size()) + 1 : r.nodes > 1)
      ++backtracked;
    if (r.best) {
      ++found;
      ASSERT_TRUE(satisfies(p, *r.best)) << "trial " << trial;
    } else {
      ++refuted;
      ASSERT_EQ(r.status, SearchStatus::Infeasible) << "trial " << trial;
      ASSERT_FALSE(points.has_value()) << "trial " << trial << ": a point exists";
    }
  }
  // The draws exercise what they are meant to: backtracking dives, points and refutations.
  EXPECT_GT(backtracked, 100) << found << " found, " << refuted << " refuted";
  EXPECT_GT(found, 200);
  EXPECT_GT(refuted, 200);
}
