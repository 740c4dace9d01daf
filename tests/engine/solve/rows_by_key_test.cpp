// Presolve's table of duplicate-row keys (solve/rows_by_key.h).

#include "solve/rows_by_key.h"

#include <gtest/gtest.h>

using namespace iastudio;

TEST(RowsByKey, KeepsEveryKeyThroughItsGrowthAndLetsAnotherRowTakeOne) {
  RowsByKey table(1);  // 16 slots: 20,000 keys make it grow ten times
  // Keys alike in their low bits (multiples of 2^40) probe past each other, and 0 is a key.
  auto keyOf = [](int i) { return static_cast<uint64_t>(i) << 40; };
  for (int i = 0; i < 20000; ++i) {
    bool inserted = false;
    EXPECT_EQ(table.find(keyOf(i), i, inserted), i);
    EXPECT_TRUE(inserted) << i;
  }
  for (int i = 0; i < 20000; ++i) {
    bool inserted = true;
    int& row = table.find(keyOf(i), -7, inserted);
    EXPECT_FALSE(inserted) << i;
    ASSERT_EQ(row, i);
    if (i % 2 == 0) row = i + 1;  // a later row takes the key, as presolve does
  }
  for (int i = 0; i < 20000; ++i) {
    bool inserted = true;
    EXPECT_EQ(table.find(keyOf(i), -7, inserted), i % 2 == 0 ? i + 1 : i);
    EXPECT_FALSE(inserted);
  }
  bool inserted = false;
  EXPECT_EQ(table.find(12345, 3, inserted), 3);  // a key never seen
  EXPECT_TRUE(inserted);
}
