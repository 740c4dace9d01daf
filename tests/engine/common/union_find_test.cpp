// Disjoint sets (common/union_find.h).

#include "common/union_find.h"

#include <gtest/gtest.h>

using namespace iastudio;

TEST(UnionFind, JoinsAreTransitiveAndReportNewMerges) {
  UnionFind sets(6);
  EXPECT_TRUE(sets.join(0, 1));
  EXPECT_TRUE(sets.join(2, 3));
  EXPECT_FALSE(sets.join(1, 0));
  EXPECT_TRUE(sets.join(1, 3));
  EXPECT_EQ(sets.find(0), sets.find(2));
  EXPECT_NE(sets.find(0), sets.find(4));
  EXPECT_NE(sets.find(4), sets.find(5));
  EXPECT_FALSE(sets.join(0, 2));
}

TEST(UnionFind, ALongChainCollapses) {
  UnionFind sets(100000);
  for (size_t i = 1; i < sets.size(); ++i) sets.join(i - 1, i);
  EXPECT_EQ(sets.find(0), sets.find(99999));
}
