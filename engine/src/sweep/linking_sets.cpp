#include "sweep/linking_sets.h"

#include "sweep/surface_groups.h"

namespace iastudio {

std::string linkingSetKindName(LinkingSetKind kind) {
  switch (kind) {
    case LinkingSetKind::OuterShell:
      return "outer shell";
    case LinkingSetKind::ThroughHole:
      return "through hole";
    case LinkingSetKind::BlindHole:
      return "blind hole";
    case LinkingSetKind::BossStep:
      return "boss/step";
  }
  return "?";
}

namespace {

std::string list(const std::vector<Id>& ids) {
  std::string s;
  for (Id id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

/// `attachedOuter`: super-vertex -> whether the set meets it through its outer sub-vertex.
LinkingSetKind classify(const SweepContext& c, const SuperVertices& sv, const LinkingSet& set,
                        const std::map<int, bool>& attachedOuter) {
  bool anySource = false, anyTarget = false, allOuter = true;
  for (const auto& [id, outer] : attachedOuter) {
    (sv[id].source ? anySource : anyTarget) = true;
    allOuter = allOuter && outer;
  }
  if (attachedOuter.size() < 2)
    c.fail("linking surfaces " + list(set.surfaces) + " touch only one source or target group");
  if (anySource && anyTarget)
    return allOuter ? LinkingSetKind::OuterShell : LinkingSetKind::ThroughHole;
  // Two sources (or two targets): which end is the opening (inner loop) and which the end wall?
  double opening = 0, end = 0;
  int openings = 0, ends = 0;
  for (const auto& [id, outer] : attachedOuter) {
    const double along = dot(sv[id].position, c.direction);
    if (outer)
      end += along, ++ends;
    else
      opening += along, ++openings;
  }
  if (!openings || !ends) return LinkingSetKind::BossStep;
  const bool endBelow = end / ends > opening / openings;
  return endBelow == anySource ? LinkingSetKind::BlindHole : LinkingSetKind::BossStep;
}

}  // namespace

LinkingSets findLinkingSets(const SweepContext& c, const SuperVertices& sv) {
  LinkingSets out;
  for (const auto& surfaces : surfacesConnectedByCurves(c.model, c.linking)) {
    LinkingSet set;
    set.id = static_cast<int>(out.list.size()) + 1;
    set.surfaces = surfaces;
    std::map<int, bool> attachedOuter;
    for (Id s : surfaces) {
      out.ofSurface[s] = set.id;
      for (Id loopId : c.model.surface(s).loops)
        for (const CurveUse& u : c.model.loop(loopId).uses)
          if (auto it = sv.subVertexOfCurve.find(u.curve); it != sv.subVertexOfCurve.end()) {
            const auto [id, k] = it->second;
            attachedOuter[id] = attachedOuter[id] || sv[id].subVertices[k].outer;
          }
    }
    for (const auto& [id, outer] : attachedOuter) set.superVertices.push_back(id);
    set.kind = classify(c, sv, set, attachedOuter);
    out.list.push_back(set);
  }
  return out;
}

}  // namespace iastudio
