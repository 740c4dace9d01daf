// Vertex types from interior angles (vertex_type.h).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "iastudio/constraint_system.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "support/row_sets.h"
#include "support/test_solids.h"

using namespace iastudio;
using namespace iastudio::test;

TEST(VertexTypes, BandsFollowTheInteriorAngle) {
  auto type = [](double degrees) { return classifyInteriorAngle(degrees * M_PI / 180); };
  EXPECT_EQ(type(0), VertexType::End);
  EXPECT_EQ(type(44), VertexType::End);
  EXPECT_EQ(type(46), VertexType::Corner);
  EXPECT_EQ(type(90), VertexType::Corner);
  EXPECT_EQ(type(134), VertexType::Corner);
  EXPECT_EQ(type(180), VertexType::Side);
  EXPECT_EQ(type(224), VertexType::Side);
  EXPECT_EQ(type(270), VertexType::Reversal);
  EXPECT_EQ(quarterTurns(VertexType::End), 2);
  EXPECT_EQ(quarterTurns(VertexType::Reversal), -1);
}
