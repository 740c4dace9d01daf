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

/// The sweep's linking sets, groups and paths, as `constraints --json` and `solve --json` show
/// them.
json sweepParts(const ConstraintSystem& system) {
  json sets = json::array(), groups = json::array(), paths = json::array();
  for (const VolumeSweep& sweep : system.sweeps) {
    const Id v = sweep.spec.volume;
    for (const LinkingSet& l : sweep.linkingSets)
      sets.push_back({{"id", l.id},
                      {"volume", v},
                      {"kind", linkingSetKindName(l.kind)},
                      {"surfaces", l.surfaces},
                      {"groups", l.superVertices}});
    // Super-vertices are "groups" and their sub-vertices "loops" in the document.
    for (const SuperVertex& g : sweep.superVertices) {
      json loops = json::array();
      for (const SubVertex& sub : g.subVertices)
        loops.push_back({{"curves", sub.curves},
                         {"outer", sub.outer},
                         {"position", {sub.position.x, sub.position.y, sub.position.z}}});
      json level = json::array();
      for (const Term& t : sweep.levels[static_cast<size_t>(g.id - 1)])
        level.push_back({t.curve, t.coefficient});
      groups.push_back({{"id", g.id},
                        {"volume", v},
                        {"role", g.source ? "source" : "target"},
                        {"surfaces", g.surfaces},
                        {"position", {g.position.x, g.position.y, g.position.z}},
                        {"loops", loops},
                        {"level", level}});
    }
    for (const SweepPath& p : sweep.paths) {
      json uses = json::array();
      for (const PathStep& st : p.steps)
        uses.push_back({{"curve", st.curve}, {"weight", st.weight}});
      paths.push_back({{"id", p.id},
                       {"volume", v},
                       {"linking_set", p.linkingSet},
                       {"source", p.fromSuperVertex},
                       {"target", p.toSuperVertex},
                       {"from_loop", p.fromSubVertex},
                       {"blind", p.blind},
                       {"uses", uses}});
    }
  }
  json out;
  out["linking_sets"] = sets;
  out["groups"] = groups;
  out["paths"] = paths;
  out["unswept"] = system.unswept;
  return out;
}

}  // namespace

std::string sweepsToJson(const ConstraintSystem& system) { return sweepParts(system).dump(); }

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
    const bool user = r.origin.kind == RowKind::User;
    rows.push_back({{"id", r.id},
                    {"kind", rowKindName(r.origin.kind)},
                    {"origin", user ? formatOrigin(r.origin)
                                    : displayName(r.origin.entityKind, r.origin.entity)},
                    {"terms", terms},
                    {"sense", senseName(r.sense)},
                    {"rhs", r.rhs},
                    {"text", r.text}});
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
  const json sweeps = sweepParts(system);
  for (const char* key : {"linking_sets", "groups", "paths", "unswept"}) out[key] = sweeps.at(key);
  const Reduction& r = system.reduction;
  out["reduction"] = {{"equality_rows", r.equalityRows},
                      {"independent", r.independent},
                      {"redundant", r.redundant},
                      {"consistent", r.consistent()},
                      {"conflict", r.conflict}};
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
  for (const VolumeSweep& sweep : system.sweeps) {
    const std::string v = displayName(EntityKind::Volume, sweep.spec.volume);
    for (const SuperVertex& g : sweep.superVertices) {
      s << v << " " << (g.source ? "source" : "target") << " group " << g.id << ": surfaces";
      for (Id id : g.surfaces) s << " " << id;
      s << "; " << g.subVertices.size() << (g.subVertices.size() == 1 ? " loop" : " loops") << "\n";
    }
    for (const LinkingSet& l : sweep.linkingSets) {
      s << v << " linking set " << l.id << " (" << linkingSetKindName(l.kind) << "): surfaces";
      for (Id id : l.surfaces) s << " " << id;
      s << "; groups";
      for (int g : l.superVertices) s << " " << g;
      s << "\n";
    }
    for (const SweepPath& p : sweep.paths) {
      s << v << " path " << p.id << " (linking set " << p.linkingSet << ", group "
        << p.fromSuperVertex << " loop " << p.fromSubVertex << " -> group " << p.toSuperVertex
        << (p.blind ? ", blind" : "") << "):";
      for (const PathStep& st : p.steps)
        s << " " << (st.weight > 0 ? "+" : st.weight < 0 ? "-" : "0") << "c" << st.curve;
      s << "\n";
    }
    for (const std::string& note : sweep.notes) s << v << " note: " << note << "\n";
  }
  for (const std::string& reason : system.unswept) s << "unswept: " << reason << "\n";
  const Reduction& r = system.reduction;
  s << "reduction: " << r.equalityRows << " equalities, " << r.independent.size()
    << " independent, " << r.redundant.size() << " redundant";
  if (!r.redundant.empty()) {
    s << " (rows";
    for (int id : r.redundant) s << " " << id;
    s << ")";
  }
  s << (r.consistent() ? "" : ", INCONSISTENT") << "\n";
  s << "curves (goal, firmness, bounds)\n";
  for (const CurveGoal& g : system.curves) {
    s << "  " << displayName(EntityKind::Curve, g.curve) << ": " << g.goal << " "
      << firmnessName(g.firmness) << " [" << g.lo << ", " << (g.hi ? std::to_string(*g.hi) : "inf")
      << "]\n";
  }
  return s.str();
}

}  // namespace iastudio
