// The ratio measure and the lexicographic comparison of ratio vectors (ratio.h).

#include "iastudio/ratio.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace iastudio;

TEST(Ratio, AboveTheGoalXOverGBelowItGOverX) {
  EXPECT_DOUBLE_EQ(goalRatio(4, 4), 1);
  EXPECT_DOUBLE_EQ(goalRatio(4, 8), 2);
  EXPECT_DOUBLE_EQ(goalRatio(4, 2), 2);
  EXPECT_DOUBLE_EQ(goalRatio(2.5, 5), 2);
  EXPECT_TRUE(std::isinf(goalRatio(4, 0)));
  EXPECT_TRUE(std::isinf(goalRatio(4, -3)));
}

TEST(Ratio, VectorsCompareWorstFirstThenTheRest) {
  EXPECT_EQ(sortedDecreasing({1, 3, 2}), (std::vector<double>{3, 2, 1}));
  EXPECT_EQ(compareRatioVectors({2, 1}, {2, 1.5}), -1);
  EXPECT_EQ(compareRatioVectors({3}, {2, 2}), 1);
  EXPECT_EQ(compareRatioVectors({2, 1}, {2, 1 + 1e-12}), 0);  // within the tolerance
  EXPECT_EQ(compareRatioVectors({2, 1}, {2, 1, 1}), -1);      // a prefix is smaller
  EXPECT_EQ(compareRatioVectors({INFINITY}, {1e300}), 1);
}
