// Pieces of a problem by its rows (solve/row_components.h), and the rows its domains alone keep.

#include "solve/row_components.h"

#include <gtest/gtest.h>

#include "support/search_variables.h"

using namespace iastudio;

TEST(RowComponents, PiecesKeepTheirRowsInTheirOwnNumbering) {
  // x0 = x2 and x1 + x3 <= 5: two pieces, {0, 2} and {1, 3}; x4 in none is a piece alone.
  SearchProblem p;
  for (int j = 0; j < 5; ++j) p.vars.push_back(test::withGoal(2.0 + j));
  p.rows.push_back({{{0, 1}, {2, -1}}, 0, 0, false, 0});
  p.rows.push_back({{{1, 1}, {3, 1}}, -kOpenRow, 5, false, 0});
  const std::vector<RowComponent> pieces = rowComponents(p);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_EQ(pieces[0].vars, (std::vector<int>{0, 2}));
  EXPECT_EQ(pieces[1].vars, (std::vector<int>{1, 3}));
  EXPECT_EQ(pieces[2].vars, (std::vector<int>{4}));
  ASSERT_EQ(pieces[0].problem.rows.size(), 1u);
  EXPECT_EQ(pieces[0].problem.rows[0].terms, (std::vector<std::pair<int, long>>{{0, 1}, {1, -1}}));
  EXPECT_EQ(pieces[1].problem.rows[0].hi, 5);
  EXPECT_EQ(pieces[0].rows, (std::vector<int>{0}));
  EXPECT_EQ(pieces[1].rows, (std::vector<int>{1}));
  EXPECT_DOUBLE_EQ(pieces[1].problem.vars[1].goals[0].goal, 5.0);
  EXPECT_TRUE(pieces[2].problem.rows.empty());
}

TEST(RowComponents, RowsTheDomainsAloneKeepNoLongerJoinPieces) {
  // Four curves of at least 1 (no upper bound) always sum to at least 4, but not to at least 5;
  // x0 - x1 <= 3 can break where x0 is unbounded above, x0 - x1 >= -100 only if x1 is.
  SearchProblem p;
  for (int j = 0; j < 4; ++j) p.vars.push_back(test::withGoal(3));
  p.vars[1].hi = 50;
  SearchRow four{{{0, 1}, {1, 1}, {2, 1}, {3, 1}}, 4, kOpenRow, false, 0};
  SearchRow five = four;
  five.lo = 5;
  SearchRow paved = four;
  paved.even = true;
  const SearchRow below{{{0, 1}, {1, -1}}, -kOpenRow, 3, false, 0};
  const SearchRow above{{{0, 1}, {1, -1}}, -100, kOpenRow, false, 0};
  EXPECT_FALSE(mayBreak(p, four));
  EXPECT_TRUE(mayBreak(p, five));
  EXPECT_TRUE(mayBreak(p, paved));  // its parity can always break
  EXPECT_TRUE(mayBreak(p, below));
  EXPECT_FALSE(mayBreak(p, above));  // x0 - x1 >= 1 - 50
  p.rows = {four, below};
  const SearchProblem kept = withoutUnbreakableRows(p);
  ASSERT_EQ(kept.rows.size(), 1u);
  EXPECT_EQ(kept.rows[0].terms.size(), 2u);
  EXPECT_EQ(rowComponents(kept).size(), 3u);  // {0, 1}, {2}, {3}
}
