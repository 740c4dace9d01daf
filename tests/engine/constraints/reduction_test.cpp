// Exact elimination of equality rows (reduction.h).

#include "iastudio/reduction.h"

#include <gtest/gtest.h>

#include "iastudio/error.h"

using namespace iastudio;

TEST(Reduction, RedundantRowsAreDroppedAndAConflictIsNamed) {
  auto row = [](int id, std::vector<std::pair<int, long>> terms, long rhs,
                const std::string& text) {
    return SparseRow{id, std::move(terms), rhs, text};
  };
  std::vector<SparseRow> rows = {
      row(1, {{1, 1}, {2, -1}}, 0, "a = b"),
      row(2, {{2, 1}, {3, -1}}, 0, "b = c"),
      row(3, {{1, 2}, {3, -2}}, 0, "2a = 2c"),  // = 2 (row 1 + row 2)
      row(4, {{3, 1}, {4, -1}}, 0, "c = d"),
  };
  const Reduction ok = reduceEqualities(rows);
  EXPECT_TRUE(ok.consistent());
  EXPECT_EQ(ok.independent, (std::vector<int>{1, 2, 4}));
  EXPECT_EQ(ok.redundant, (std::vector<int>{3}));
  // a fixed at 3 and d fixed at 4 contradict a = b = c = d.
  rows.push_back(row(5, {{1, 1}}, 3, "a fixed = 3"));
  rows.push_back(row(6, {{4, 1}}, 4, "d fixed = 4"));
  const Reduction bad = reduceEqualities(rows);
  EXPECT_FALSE(bad.consistent());
  EXPECT_EQ(bad.conflict, (std::vector<int>{1, 2, 4, 5, 6}));
  EXPECT_NE(bad.conflictText.find("a fixed = 3\n"), std::string::npos);
}

TEST(Reduction, ConflictValueAndCombinationAreExact) {
  // 2a = 2b and a - b = 1 combine into 0 = 2 (exactly, fraction-free).
  const Reduction r = reduceEqualities(
      {{10, {{1, 2}, {2, -2}}, 0, "2a = 2b"}, {20, {{1, 1}, {2, -1}}, 1, "a - b = 1"}});
  ASSERT_FALSE(r.consistent());
  EXPECT_EQ(r.conflict, (std::vector<int>{10, 20}));
  EXPECT_NE(r.conflictValue, 0);
  EXPECT_EQ(r.conflictText, "2a = 2b\na - b = 1\n");
}

TEST(Reduction, EarlierRowsArePreferredAsPivots) {
  // Row 3 is the sum of rows 1 and 2, whichever order they come in: the later one is redundant.
  const Reduction r = reduceEqualities({{3, {{1, 1}, {3, -1}}, 0, "a = c"},
                                        {1, {{1, 1}, {2, -1}}, 0, "a = b"},
                                        {2, {{2, 1}, {3, -1}}, 0, "b = c"}});
  EXPECT_TRUE(r.consistent());
  EXPECT_EQ(r.independent, (std::vector<int>{3, 1}));
  EXPECT_EQ(r.redundant, (std::vector<int>{2}));
}

TEST(Reduction, CoefficientsBeyondSixtyFourBitsAreRefusedNotWrapped) {
  // A chain that doubles its coefficients: x_{k+1} = 2^31 x_k for ever-larger fill.
  std::vector<SparseRow> rows;
  for (int k = 0; k < 6; ++k) rows.push_back({k, {{k, 1L << 31}, {k + 1, -1}}, 0, ""});
  rows.push_back({99, {{6, 1}}, 1, "last fixed"});
  rows.push_back({100, {{0, 1}}, 1, "first fixed"});
  EXPECT_THROW((void)reduceEqualities(rows), Error);
}
