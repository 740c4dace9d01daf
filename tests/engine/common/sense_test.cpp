// One meaning of a row's sense everywhere (sense.h).

#include "iastudio/sense.h"

#include <gtest/gtest.h>

using namespace iastudio;

TEST(Sense, NamesRoundTrip) {
  for (Sense s : {Sense::Equal, Sense::LessEqual, Sense::GreaterEqual, Sense::Even})
    EXPECT_EQ(parseSense(senseName(s)), s);
  EXPECT_FALSE(parseSense("<").has_value());
}

TEST(Sense, EvenMeansEvenAndAtLeastFourAboveTheRhs) {
  EXPECT_TRUE(senseHolds(Sense::Even, 4, 0));
  EXPECT_FALSE(senseHolds(Sense::Even, 2, 0));  // even but below 4
  EXPECT_FALSE(senseHolds(Sense::Even, 5, 0));  // odd
  EXPECT_TRUE(senseHolds(Sense::Even, 6, 2));   // a triprimitive: even and at least 6
  EXPECT_FALSE(senseHolds(Sense::Even, 4, 2));
  EXPECT_TRUE(senseHolds(Sense::Even, 5, 1));  // odd and at least 5
}

TEST(Sense, InequalitiesAndEqualityAtTheirBoundaries) {
  EXPECT_TRUE(senseHolds(Sense::Equal, 3, 3));
  EXPECT_FALSE(senseHolds(Sense::Equal, 4, 3));
  EXPECT_TRUE(senseHolds(Sense::LessEqual, 3, 3));
  EXPECT_FALSE(senseHolds(Sense::LessEqual, 4, 3));
  EXPECT_TRUE(senseHolds(Sense::GreaterEqual, 3, 3));
  EXPECT_FALSE(senseHolds(Sense::GreaterEqual, 2, 3));
  // Sums past 64 bits still compare exactly.
  const __int128 huge = static_cast<__int128>(1) << 100;
  EXPECT_TRUE(senseHolds(Sense::GreaterEqual, huge, 1));
  EXPECT_FALSE(senseHolds(Sense::Equal, huge, 0));
}
