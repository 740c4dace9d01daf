// The constraint system as JSON and as text (constraint_json.h).

#include "iastudio/constraint_json.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "iastudio/examples.h"

using namespace iastudio;
using nlohmann::json;

namespace {
ConstraintSystem throughHoleSwept(const Model& m) {
  Settings s;
  s.sweeps[1].volume = 1;
  s.sweeps[1].direction = Vec3{0, 0, -1};
  return buildConstraintSystem(m, s);
}
}  // namespace

TEST(ConstraintJson, EveryRowSurfaceCurveAndSweepPartIsInTheDocument) {
  const Model m = buildExample("through-hole-block");
  const ConstraintSystem system = throughHoleSwept(m);
  const json doc = json::parse(constraintSystemToJson(m, system));
  ASSERT_EQ(doc["surfaces"].size(), m.surfaces().size());
  ASSERT_EQ(doc["constraints"].size(), system.rows.size());
  ASSERT_EQ(doc["curves"].size(), m.curves().size());
  for (size_t i = 0; i < system.rows.size(); ++i) {
    const ConstraintRow& r = system.rows[i];
    const json& row = doc["constraints"][i];
    EXPECT_EQ(row["id"], r.id);
    EXPECT_EQ(row["kind"], rowKindName(r.origin.kind));
    EXPECT_EQ(row["sense"], senseName(r.sense));
    EXPECT_EQ(row["text"], r.text);
    EXPECT_EQ(row["terms"].size(), r.terms.size());
  }
  EXPECT_EQ(doc["linking_sets"].size(), system.sweeps[0].linkingSets.size());
  EXPECT_EQ(doc["groups"].size(), system.sweeps[0].superVertices.size());
  EXPECT_EQ(doc["paths"].size(), system.sweeps[0].paths.size());
  EXPECT_EQ(doc["reduction"]["consistent"], true);
  EXPECT_EQ(doc["reduction"]["independent"].size(), system.reduction.independent.size());
}

TEST(ConstraintJson, UserRowsAreNamedByTheirNumber) {
  const Model m = buildExample("l-block");
  Settings s;
  s.constraints = {"c2 + c3 >= c4 + 4"};
  const ConstraintSystem system = buildConstraintSystem(m, s);
  const json doc = json::parse(constraintSystemToJson(m, system));
  const json& user = doc["constraints"].back();
  EXPECT_EQ(user["kind"], "user");
  EXPECT_EQ(user["origin"], "user constraint 1");
  EXPECT_EQ(user["rhs"], 4);
}

TEST(ConstraintJson, TheSummaryListsRowsGroupsAndTheReduction) {
  const Model m = buildExample("through-hole-block");
  const ConstraintSystem system = throughHoleSwept(m);
  const std::string text = constraintSystemSummary(m, system);
  EXPECT_NE(text.find(std::to_string(system.rows.size()) + " constraints\n"), std::string::npos);
  for (const ConstraintRow& r : system.rows)
    EXPECT_NE(text.find(std::to_string(r.id) + ". " + r.text + "\n"), std::string::npos) << r.text;
  EXPECT_NE(text.find("volume 1 source group 1"), std::string::npos);
  EXPECT_NE(text.find("linking set 2 (through hole)"), std::string::npos);
  EXPECT_NE(
      text.find("reduction: " + std::to_string(system.reduction.equalityRows) + " equalities"),
      std::string::npos);
}
