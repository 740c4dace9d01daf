// The `info --json` document: the fields other tools rely on, checked against the model.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "iastudio/examples.h"
#include "iastudio/model_json.h"

using namespace iastudio;

TEST(ModelJson, CamShaftDocumentMatchesTheModel) {
  const Model model = buildExample("cam-shaft");
  const auto doc = nlohmann::json::parse(modelToJson(model));
  ASSERT_EQ(doc["volumes"].size(), 1u);
  EXPECT_EQ(doc["volumes"][0]["surfaces"].size(), 9u);
  ASSERT_EQ(doc["surfaces"].size(), 9u);
  ASSERT_EQ(doc["curves"].size(), 18u);
  ASSERT_EQ(doc["vertices"].size(), 12u);
  size_t loops = 0;
  for (const auto& s : doc["surfaces"]) {
    EXPECT_EQ(s["volume"], 1);
    const Surface& surface = model.surface(s["id"]);
    ASSERT_EQ(s["loops"].size(), surface.loops.size());
    for (size_t l = 0; l < surface.loops.size(); ++l) {
      const Loop& loop = model.loop(surface.loops[l]);
      ASSERT_EQ(s["loops"][l].size(), loop.uses.size());
      for (size_t u = 0; u < loop.uses.size(); ++u) {
        EXPECT_EQ(s["loops"][l][u]["curve"], loop.uses[u].curve);
        EXPECT_EQ(s["loops"][l][u]["sense"], loop.uses[u].sense);
      }
    }
    loops += s["loops"].size();
    EXPECT_DOUBLE_EQ(s["area"].get<double>(), surface.area);
    EXPECT_EQ(s["centroid"].size(), 3u);
  }
  EXPECT_EQ(loops, 12u);
  for (const auto& c : doc["curves"]) {
    const Curve& curve = model.curve(c["id"]);
    EXPECT_DOUBLE_EQ(c["length"].get<double>(), curve.length);
    EXPECT_DOUBLE_EQ(c["midpoint"][2].get<double>(), curve.midpoint.z);
    EXPECT_EQ(c["surfaces"].get<std::vector<int>>(), curve.surfaces);
    EXPECT_EQ(c["start"].size(), 3u);
    EXPECT_EQ(c["end"].size(), 3u);
  }
  EXPECT_EQ(doc["vertices"][0]["point"].size(), 3u);
}
