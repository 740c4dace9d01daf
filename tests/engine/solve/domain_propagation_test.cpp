// Bound propagation with a trail (solve/domain_propagation.h).

#include "solve/domain_propagation.h"

#include <gtest/gtest.h>

using namespace iastudio;

namespace {
SearchVariable domain(long lo, long hi, int parity = -1) {
  SearchVariable v;
  v.lo = lo, v.hi = hi, v.parity = parity;
  return v;
}
}  // namespace

TEST(DomainPropagation, RowsTightenBoundsBothWaysAndUndoRestoresThem) {
  // x + y = 10, x in [1, 8], y in [4, 20]: y in [4, 9], x in [1, 6].
  SearchProblem p;
  p.vars = {domain(1, 8), domain(4, 20)};
  p.rows.push_back({{{0, 1}, {1, 1}}, 10, 10, false, 0});
  Propagator prop(p);
  prop.queueAll();
  ASSERT_TRUE(prop.propagate());
  EXPECT_EQ(prop.hi(0), 6);
  EXPECT_EQ(prop.hi(1), 9);
  const size_t mark = prop.mark();
  ASSERT_TRUE(prop.restrict(0, 3, 3));
  ASSERT_TRUE(prop.propagate());
  EXPECT_TRUE(prop.fixed(1));
  EXPECT_EQ(prop.lo(1), 7);
  prop.undo(mark);
  EXPECT_EQ(prop.lo(0), 1);
  EXPECT_EQ(prop.hi(1), 9);
}

TEST(DomainPropagation, AParityRowFixesItsLastOddVariablesParity) {
  // x + y + 2 z even: with x = 3, y must be odd.
  SearchProblem p;
  p.vars = {domain(1, 9), domain(1, 9), domain(1, 9)};
  p.rows.push_back({{{0, 1}, {1, 1}, {2, 2}}, 4, kOpenRow, true, 0});
  Propagator prop(p);
  ASSERT_TRUE(prop.restrict(0, 3, 3));
  ASSERT_TRUE(prop.propagate());
  EXPECT_EQ(prop.parity(1), 1);
  EXPECT_EQ(prop.lo(1), 1);
  EXPECT_EQ(prop.hi(1), 9);
  // y = 4 then contradicts it.
  EXPECT_FALSE(prop.restrict(1, 4, 4));
}

TEST(DomainPropagation, AContradictionIsFoundAndNamesItsRow) {
  SearchProblem p;
  p.vars = {domain(1, 3), domain(1, 3)};
  p.rows.push_back({{{0, 1}, {1, 1}}, 7, kOpenRow, false, 0});
  Propagator prop(p);
  prop.queueAll();
  EXPECT_FALSE(prop.propagate());
  EXPECT_EQ(prop.conflictRow(), 0);
}

TEST(DomainPropagation, CreepingBoundsStopAsStalledNotAsAProof) {
  // x >= y + 1 and y >= x over unbounded domains: no point, but bounds only creep upward.
  SearchProblem p;
  p.vars = {domain(0, kNoBound), domain(0, kNoBound)};
  p.rows.push_back({{{0, 1}, {1, -1}}, 1, kOpenRow, false, 0});
  p.rows.push_back({{{1, 1}, {0, -1}}, 0, kOpenRow, false, 0});
  Propagator prop(p);
  prop.queueAll();
  EXPECT_TRUE(prop.propagate());  // not refuted...
  EXPECT_TRUE(prop.stalled());    // ...but stopped short
}

TEST(DomainPropagation, AWatchedPropagationStopsShortWhenTheTimeIsUp) {
  // x0 <= x1 <= ... <= x4999 <= 100000 over 4,999 rows: bringing x0's upper bound down from
  // x4999's takes a pass over every row.
  SearchProblem p;
  const int n = 5000;
  for (int j = 0; j < n; ++j) p.vars.push_back(domain(0, j == n - 1 ? 100000 : kNoBound));
  for (int j = 0; j + 1 < n; ++j) p.rows.push_back({{{j, 1}, {j + 1, -1}}, -kOpenRow, 0, false, 0});
  Propagator free(p);
  free.queueAll();
  ASSERT_TRUE(free.propagate());
  EXPECT_FALSE(free.stalled());
  EXPECT_EQ(free.hi(0), 100000);
  SearchLimits past;
  past.deadline = SolveClock::now() - std::chrono::seconds(1);
  Propagator watched(p);
  watched.watch(past);
  watched.queueAll();
  EXPECT_TRUE(watched.propagate());  // stopped short: proves nothing either way
  EXPECT_TRUE(watched.stalled());
}

TEST(DomainPropagation, AnEqualityDecidesParitiesAndVariablesOfKnownParityCount) {
  // 2 a - b - c - 2 k = 0 (a paved face's row after elimination: k its helper) with b even but
  // not fixed: c is even too, so c = 1 is refuted at once. Before, only parity rows were read
  // mod 2 and only fixed terms counted as known: a box with c = 1 and k unbounded was left to
  // a dive that could not exhaust it (a 4-variable file left unproved after 0.6 s).
  SearchProblem p;
  p.vars = {domain(1, 4), domain(4, kNoBound, 0), domain(-2, 1), domain(-kNoBound, kNoBound)};
  p.rows.push_back({{{0, 2}, {1, -1}, {2, -1}, {3, -2}}, 0, 0, false, 0});
  Propagator prop(p);
  prop.queueAll();
  ASSERT_TRUE(prop.propagate());
  EXPECT_EQ(prop.parity(2), 0);
  EXPECT_EQ(prop.lo(2), -2);
  EXPECT_EQ(prop.hi(2), 0);
  const size_t mark = prop.mark();
  EXPECT_FALSE(prop.restrict(2, 1, 1));
  prop.undo(mark);
  // An odd right-hand side asks for the other parity.
  p.rows[0].lo = p.rows[0].hi = 3;
  Propagator odd(p);
  odd.queueAll();
  ASSERT_TRUE(odd.propagate());
  EXPECT_EQ(odd.parity(2), 1);
  EXPECT_EQ(odd.lo(2), -1);
  EXPECT_EQ(odd.hi(2), 1);
}
