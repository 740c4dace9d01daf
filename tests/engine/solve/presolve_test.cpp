// Presolve: exact reductions, and the columns read back (solve/presolve.h).

#include "solve/presolve.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace iastudio;

namespace {

ProblemVariable var(std::optional<long> lo, std::optional<long> hi, std::optional<double> goal) {
  ProblemVariable v;
  v.lo = lo, v.hi = hi, v.goal = goal;
  return v;
}
ProblemRow row(std::vector<std::pair<int, long>> terms, Sense sense, long rhs) {
  ProblemRow r;
  r.terms = std::move(terms), r.sense = sense, r.rhs = rhs;
  return r;
}

}  // namespace

TEST(Presolve, EqualitiesOfTwoColumnsBecomeOneClassWithEveryGoal) {
  // a = b, b = c + 2, c + d = 10: one class {a, b, c, d} with four goals, no row left.
  Problem p;
  p.variables = {var(1, {}, 3.0), var(1, {}, 5.0), var(1, {}, 2.0), var(1, {}, 4.0)};
  p.rows = {row({{0, 1}, {1, -1}}, Sense::Equal, 0), row({{1, 1}, {2, -1}}, Sense::Equal, 2),
            row({{2, 1}, {3, 1}}, Sense::Equal, 10)};
  const Presolved pre = presolve(p);
  ASSERT_FALSE(pre.infeasible);
  ASSERT_EQ(pre.problem.vars.size(), 1u);
  EXPECT_TRUE(pre.problem.rows.empty());
  EXPECT_EQ(pre.problem.vars[0].goals.size(), 4u);
  EXPECT_EQ(pre.sizes.merged, 3u);
  // Every class value maps to columns that keep the rows; d's bound (>= 1) bounds the class.
  for (long value = pre.problem.vars[0].lo; value <= pre.problem.vars[0].hi && value < 20;
       ++value) {
    const std::vector<long> x = columnValues(p, pre, {value});
    EXPECT_TRUE(checkSolution(p, x).none()) << value;
  }
}

TEST(Presolve, ACubitParitySlackBecomesAParityRowAndIsReadBack) {
  // -x0 - x1 - x2 + 2 e = 0 with e >= 2: x0 + x1 + x2 even and at least 4.
  Problem p;
  p.variables = {var(1, {}, 1.0), var(1, {}, 1.0), var(1, {}, 1.0), var(2, {}, {})};
  p.rows = {row({{0, -1}, {1, -1}, {2, -1}, {3, 2}}, Sense::Equal, 0)};
  const Presolved pre = presolve(p);
  ASSERT_EQ(pre.problem.rows.size(), 1u);
  const SearchRow& r = pre.problem.rows[0];
  EXPECT_TRUE(r.even);
  EXPECT_EQ(r.residue, 0);
  EXPECT_EQ(r.lo, 4);
  EXPECT_EQ(pre.sizes.slacks, 1u);
  EXPECT_EQ(pre.columns[3].kind, ColumnSource::Kind::Slack);
  const std::vector<long> x = columnValues(p, pre, {1, 1, 2});
  EXPECT_EQ(x[3], 2);  // e read back from its row
  EXPECT_TRUE(checkSolution(p, x).none());
}

TEST(Presolve, FixedValuesSingletonRowsAndDuplicatesFold) {
  // c fixed to 3; "2 b >= 5" is b >= 3; a + c = b twice (a duplicate); a <= 9 satisfied by a's hi.
  Problem p;
  p.variables = {var(1, 5, 2.0), var(1, {}, 4.0), var(3, 3, 3.0)};
  p.rows = {row({{0, 1}, {2, 1}, {1, -1}}, Sense::Equal, 0),
            row({{0, 1}, {2, 1}, {1, -1}}, Sense::Equal, 0), row({{1, 2}}, Sense::GreaterEqual, 5),
            row({{0, 1}}, Sense::LessEqual, 9)};
  const Presolved pre = presolve(p);
  ASSERT_FALSE(pre.infeasible);
  EXPECT_EQ(pre.sizes.fixed, 1u);
  EXPECT_GE(pre.sizes.singletonRows + pre.sizes.satisfiedRows + pre.sizes.duplicateRows, 2u);
  // a + 3 = b merges a and b; b >= 3 and a <= 5 bound the class.
  ASSERT_EQ(pre.problem.vars.size(), 1u);
  for (long value = pre.problem.vars[0].lo; value <= pre.problem.vars[0].hi; ++value)
    EXPECT_TRUE(checkSolution(p, columnValues(p, pre, {value})).none()) << value;
}

TEST(Presolve, ContradictionsAreProvedWithTheirRows) {
  // x = y, y = x + 1.
  Problem p;
  p.variables = {var(1, {}, 2.0), var(1, {}, 2.0)};
  p.rows = {row({{0, 1}, {1, -1}}, Sense::Equal, 0), row({{0, 1}, {1, -1}}, Sense::Equal, -1)};
  const Presolved pre = presolve(p);
  EXPECT_TRUE(pre.infeasible);
  EXPECT_FALSE(pre.contradictionRows.empty());
  // A row with no terms that cannot hold.
  Problem q;
  q.rows = {row({}, Sense::Equal, 1)};
  EXPECT_TRUE(presolve(q).infeasible);
  // An even row over one even coefficient with an odd residue.
  Problem r;
  r.variables = {var(1, {}, 2.0)};
  r.rows = {row({{0, 2}}, Sense::Even, 1)};
  EXPECT_TRUE(presolve(r).infeasible);
}

TEST(Presolve, StopsWhenItsLimitsSayStopAndOtherwiseRunsToTheEnd) {
  // A chain x0 = x1 = ... = x3000 with a goal each: one class once every row is examined.
  Problem p;
  for (int j = 0; j <= 3000; ++j) p.variables.push_back(var(1, {}, 2.0 + j % 5));
  for (int j = 0; j < 3000; ++j) p.rows.push_back(row({{j, 1}, {j + 1, -1}}, Sense::Equal, 0));
  SearchLimits past;
  past.deadline = SolveClock::now() - std::chrono::seconds(1);
  const Presolved stopped = presolve(p, &past);
  EXPECT_TRUE(stopped.stopped);
  EXPECT_FALSE(stopped.infeasible);
  SearchLimits ample;
  ample.deadline = SolveClock::now() + std::chrono::hours(1);
  const Presolved whole = presolve(p, &ample);
  EXPECT_FALSE(whole.stopped);
  EXPECT_EQ(whole.sizes.classes, 1u);
  EXPECT_EQ(whole.problem.vars.front().goals.size(), 3001u);
}

TEST(Presolve, AGoallessColumnGetsABoundOnlyWhereLargerValuesOnlyHelpItsRows) {
  // s (no goal, >= 1) in x0 + s even >= 4 (needs s >= 3 at x0 = 1) and x1 + s >= 6 (s >= 5 at
  // x1 = 1): s <= 69, 64 past the larger need (both parities stay). t (no goal) in a >= row
  // and in x1 - t <= 2, where a larger t helps too; u (no goal) in two <= rows, where it does
  // not.
  Problem p;
  p.variables = {var(1, 4, 2.0), var(1, 4, 3.0), var(1, {}, {}), var(1, {}, {}), var(1, {}, {})};
  p.rows = {row({{0, 1}, {2, 1}}, Sense::Even, 0),
            row({{1, 1}, {2, 1}}, Sense::GreaterEqual, 6),
            row({{1, 1}, {3, 1}, {0, 1}}, Sense::GreaterEqual, 3),
            row({{1, 1}, {3, -1}}, Sense::LessEqual, 2),
            row({{0, 1}, {4, 1}}, Sense::LessEqual, 9),
            row({{1, 1}, {4, 1}}, Sense::LessEqual, 8)};
  const Presolved pre = presolve(p);
  ASSERT_FALSE(pre.infeasible);
  auto domainOf = [&](int column) {
    const ColumnSource& s = pre.columns[static_cast<size_t>(column)];
    EXPECT_EQ(s.kind, ColumnSource::Kind::Class);
    return pre.problem.vars[static_cast<size_t>(s.var)];
  };
  EXPECT_EQ(domainOf(2).hi, 5 + 64);
  EXPECT_EQ(domainOf(3).hi, 2 + 64);  // x1 - t <= 2 needs t >= 2 at x1 = 4, the >= row 1
  EXPECT_TRUE(isUnbounded(domainOf(4).hi));
  EXPECT_EQ(pre.sizes.capped, 2u);
}

TEST(Presolve, MergedRowsAndClassesKeepEveryProblemRowAndColumn) {
  // a + b + c >= 3, then the same terms unsorted (>= 4) and with d - d among them (<= 9): one
  // row, 4 <= a + b + c <= 9, read back to all three. d = e = f: one class of three columns.
  Problem p;
  for (int j = 0; j < 6; ++j) p.variables.push_back(var(0, 5, 2.0 + j));
  p.rows = {row({{0, 1}, {1, 1}, {2, 1}}, Sense::GreaterEqual, 3),
            row({{2, 1}, {0, 1}, {1, 1}}, Sense::GreaterEqual, 4),
            row({{1, 1}, {3, 1}, {0, 1}, {3, -1}, {2, 1}}, Sense::LessEqual, 9),
            row({{3, 1}, {4, -1}}, Sense::Equal, 0), row({{4, 1}, {5, -1}}, Sense::Equal, 0)};
  const Presolved pre = presolve(p);
  ASSERT_FALSE(pre.infeasible);
  EXPECT_EQ(pre.sizes.duplicateRows, 2u);
  ASSERT_EQ(pre.problem.rows.size(), 1u);
  EXPECT_EQ(pre.problem.rows[0].lo, 4);
  EXPECT_EQ(pre.problem.rows[0].hi, 9);
  std::vector<int> origins = pre.rowOrigins[0];
  std::sort(origins.begin(), origins.end());
  EXPECT_EQ(origins, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(pre.problem.vars.size(), 4u);
  std::vector<std::vector<int>> columns = pre.varColumns;
  for (auto& c : columns) std::sort(c.begin(), c.end());
  std::sort(columns.begin(), columns.end());
  EXPECT_EQ(columns, (std::vector<std::vector<int>>{{0}, {1}, {2}, {3, 4, 5}}));
  EXPECT_EQ(pre.problem.vars[3].goals.size(), 3u);
}
