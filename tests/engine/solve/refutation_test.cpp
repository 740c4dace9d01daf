// Exact refutations found before any program (solve/refutation.h).

#include "solve/refutation.h"

#include <gtest/gtest.h>

using namespace iastudio;

namespace {

Problem problem(std::vector<ProblemVariable> vars, std::vector<ProblemRow> rows) {
  Problem p;
  p.variables = std::move(vars);
  p.rows = std::move(rows);
  return p;
}
ProblemVariable var(std::optional<long> lo, std::optional<long> hi) {
  ProblemVariable v;
  v.lo = lo, v.hi = hi;
  return v;
}

}  // namespace

TEST(Refutation, AnOddRightHandSideOverEvenCoefficientsRefutesItself) {
  const Problem p = problem({var(1, std::nullopt), var(1, std::nullopt)},
                            {{{{0, 2}, {1, 4}}, Sense::Equal, 3, "2a + 4b = 3"}});
  const auto c = singleRowConflict(p, {0});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->rows, std::vector<int>{0});
  EXPECT_TRUE(c->variables.empty());
}

TEST(Refutation, AnEvenRowIsEvenAboveItsRhs) {
  // 2a even above rhs 1: 2a - 1 is odd, never even.
  const Problem p = problem({var(1, std::nullopt)}, {{{{0, 2}}, Sense::Even, 1, "2a - 1 even"}});
  EXPECT_TRUE(singleRowConflict(p, {0}).has_value());
  // An inequality over even coefficients is no conflict.
  const Problem q =
      problem({var(1, std::nullopt)}, {{{{0, 2}}, Sense::GreaterEqual, 3, "2a >= 3"}});
  EXPECT_FALSE(singleRowConflict(q, {0}).has_value());
}

TEST(Refutation, ASingleVariableFixedOutsideItsBoundsNamesTheBound) {
  const Problem p = problem({var(0, std::nullopt)}, {{{{0, 1}}, Sense::Equal, -6, "x = -6"}});
  const auto c = singleRowConflict(p, {0});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->variables, std::vector<int>{0});
}

TEST(Refutation, EqualitiesWithFixedVariablesCombineIntoZeroEqualsK) {
  // a = b, b = c, a fixed 3, c fixed 4: the rows and both fixed bounds.
  const Problem p = problem({var(3, 3), var(1, std::nullopt), var(4, 4)},
                            {{{{0, 1}, {1, -1}}, Sense::Equal, 0, "a = b"},
                             {{{1, 1}, {2, -1}}, Sense::Equal, 0, "b = c"}});
  const auto c = equalityConflict(p, {0, 1, 2}, {0, 1});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->rows, (std::vector<int>{0, 1}));
  EXPECT_EQ(c->variables, (std::vector<int>{0, 2}));
  // Consistent fixed values: nothing to refute.
  Problem q = p;
  q.variables[2] = var(3, 3);
  EXPECT_FALSE(equalityConflict(q, {0, 1, 2}, {0, 1}).has_value());
}
