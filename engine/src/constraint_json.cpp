#include "iastudio/constraint_json.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace iastudio {

using json = nlohmann::ordered_json;

namespace {
bool labelled(const SurfaceAnalysis& a) {
  return a.scheme == Scheme::Map || a.scheme == Scheme::Submap;
}
}  // namespace

std::string constraintSystemToJson(const Model& model, const ConstraintSystem& system, int indent) {
  json out;
  json surfaces = json::array();
  for (const SurfaceAnalysis& a : system.surfaces) {
    json vertices = json::array(), uses = json::array();
    for (const LoopLabels& l : a.loops) {
      const Loop& loop = model.loop(l.loop);
      for (size_t k = 0; k < loop.uses.size(); ++k) {
        vertices.push_back(
            {{"vertex", loop.vertices[k]},
             {"loop", l.loop},
             {"type", vertexTypeName(l.vertexTypes[k])},
             {"angle", std::round(loop.interiorAngles[k] * 180 / M_PI * 1e6) / 1e6}});
        uses.push_back({{"curve", loop.uses[k].curve},
                        {"loop", l.loop},
                        {"label", labelled(a) ? labelName(l.labels[k]) : ""}});
      }
    }
    surfaces.push_back({{"id", a.surface},
                        {"scheme", schemeName(a.scheme)},
                        {"reason", a.reason},
                        {"vertices", vertices},
                        {"uses", uses}});
  }
  out["surfaces"] = surfaces;
  json rows = json::array();
  for (const ConstraintRow& r : system.rows) {
    json terms = json::array();
    for (const Term& t : r.terms) terms.push_back({t.curve, t.coefficient});
    rows.push_back(
        {{"id", r.id},
         {"kind", r.origin.kind},
         {"origin", displayName(r.origin.kind == "user" ? EntityKind::Curve : r.origin.entityKind,
                                r.origin.entity)},
         {"terms", terms},
         {"sense", senseName(r.sense)},
         {"rhs", r.rhs},
         {"text", r.text}});
    if (r.origin.kind == "user") rows.back()["origin"] = formatOrigin(r.origin);
  }
  out["constraints"] = rows;
  json curves = json::array();
  for (const CurveGoal& g : system.curves)
    curves.push_back({{"id", g.curve},
                      {"goal", g.goal},
                      {"firmness", firmnessName(g.firmness)},
                      {"lo", g.lo},
                      {"hi", g.hi ? json(*g.hi) : json(nullptr)},
                      {"size", g.size}});
  out["curves"] = curves;
  return out.dump(indent);
}

std::string constraintSystemSummary(const Model& model, const ConstraintSystem& system) {
  std::ostringstream s;
  for (const SurfaceAnalysis& a : system.surfaces) {
    s << displayName(EntityKind::Surface, a.surface) << ": " << schemeName(a.scheme) << " ("
      << a.reason << ")\n";
    for (const LoopLabels& l : a.loops) {
      const Loop& loop = model.loop(l.loop);
      s << "  " << (l.outer ? "outer" : "inner") << " loop " << l.loop << ":";
      for (size_t k = 0; k < loop.uses.size(); ++k) {
        s << " [v" << loop.vertices[k] << " " << vertexTypeName(l.vertexTypes[k]) << "] c"
          << loop.uses[k].curve;
        if (labelled(a)) s << " " << labelName(l.labels[k]);
      }
      s << "\n";
    }
  }
  s << system.rows.size() << " constraints\n";
  for (const ConstraintRow& r : system.rows) s << "  " << r.id << ". " << r.text << "\n";
  s << "curves (goal, firmness, bounds)\n";
  for (const CurveGoal& g : system.curves) {
    s << "  " << displayName(EntityKind::Curve, g.curve) << ": " << g.goal << " "
      << firmnessName(g.firmness) << " [" << g.lo << ", " << (g.hi ? std::to_string(*g.hi) : "inf")
      << "]\n";
  }
  return s.str();
}

}  // namespace iastudio
