// The settings document (settings.h).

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

TEST(Settings, JsonRoundTripAndFieldErrors) {
  const std::string text = R"({"format": "iastudio-settings/1", "size": 0.5, "closed_curve_min": 4,
    "volumes": {"1": {"size": 0.4}},
    "surfaces": {"4": {"size": 0.3, "scheme": "pave", "loop_min": 4, "vertex_types": {"7": "corner"}}},
    "curves": {"3": {"intervals": 8, "firmness": "hard", "lo": 2, "hi": 20}},
    "constraints": ["c2 + c3 >= c4 + c5 + 4"]})";
  const Settings s = parseSettingsJson(text, "a.json");
  EXPECT_EQ(*s.size, 0.5);
  EXPECT_EQ(*s.closedCurveMinimum, 4);
  EXPECT_EQ(*s.surfaces.at(4).scheme, Scheme::Pave);
  EXPECT_EQ(s.surfaces.at(4).vertexTypes.at(7), VertexType::Corner);
  EXPECT_EQ(*s.curves.at(3).firmness, Firmness::Hard);
  EXPECT_EQ(*s.curves.at(3).hi, 20);
  const Settings again = parseSettingsJson(settingsToJson(s), "b.json");
  EXPECT_EQ(settingsToJson(again), settingsToJson(s));
  auto error = [](const std::string& doc) {
    try {
      (void)parseSettingsJson(doc, "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error(R"({"curves": {"3": {"lo": 2.5}}})"),
            "s.json: curves.3.lo: expected a whole number, got 2.5");
  EXPECT_EQ(error(R"({"surfaces": {"x": {}}})"),
            "s.json: surfaces.x: 'x' is not an id (1, 2, ...)");
  EXPECT_EQ(
      error(R"({"surfaces": {"2": {"scheme": "hexagon"}}})"),
      "s.json: surfaces.2.scheme: unknown scheme 'hexagon' (map, submap, pave, triprimitive)");
  EXPECT_EQ(error(R"({"sizes": 3})"), "s.json: document.sizes: unknown field");
  EXPECT_EQ(error(R"({"closed_curve_min": 2.5})"),
            "s.json: closed_curve_min: expected a whole number, got 2.5");
  EXPECT_NE(error("{not json").find("s.json: not valid JSON"), std::string::npos);
}
