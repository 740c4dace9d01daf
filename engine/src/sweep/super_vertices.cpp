#include "sweep/super_vertices.h"

#include "common/union_find.h"
#include "sweep/surface_groups.h"

namespace iastudio {

std::vector<Id> SuperVertices::verticesOf(int id) const {
  std::vector<Id> vertices;
  for (const auto& [v, s] : ofVertex)
    if (s == id) vertices.push_back(v);
  return vertices;
}

namespace {

void addSuperVertex(const SweepContext& c, bool source, const std::vector<Id>& surfaces,
                    SuperVertices& out) {
  const Model& m = c.model;
  SuperVertex sv;
  sv.id = static_cast<int>(out.list.size()) + 1;
  sv.source = source;
  sv.surfaces = surfaces;
  std::map<Id, int> uses;
  double area = 0;
  Vec3 weighted{};
  for (Id s : surfaces) {
    area += m.surface(s).area;
    weighted = weighted + m.surface(s).area * m.surface(s).centroid;
    for (Id loopId : m.surface(s).loops)
      for (const CurveUse& u : m.loop(loopId).uses) ++uses[u.curve];
  }
  sv.position = area > 0 ? (1.0 / area) * weighted : m.surface(surfaces.front()).centroid;
  // Remaining curves: used once within the group; their connected pieces are the sub-vertices.
  std::vector<Id> remaining;
  for (const auto& [curve, n] : uses)
    if (n == 1) remaining.push_back(curve);
  UnionFind byVertex(m.vertices().size());
  auto at = [](Id vertex) { return static_cast<size_t>(vertex - 1); };
  for (Id curve : remaining) byVertex.join(at(m.curve(curve).start), at(m.curve(curve).end));
  std::map<size_t, std::vector<Id>> loops;
  for (Id curve : remaining) loops[byVertex.find(at(m.curve(curve).start))].push_back(curve);
  double biggest = -1;
  size_t outer = 0;
  for (auto& [root, curves] : loops) {
    BoundingBox box;
    for (Id curve : curves)
      for (const Vec3& p : m.curve(curve).polyline) box.add(p - dot(p, c.direction) * c.direction);
    if (box.diagonal() > biggest) biggest = box.diagonal(), outer = sv.subVertices.size();
    sv.subVertices.push_back({curves, false, m.curve(curves.front()).midpoint});
  }
  if (!sv.subVertices.empty()) sv.subVertices[outer].outer = true;
  for (Id s : surfaces)
    for (Id loopId : m.surface(s).loops)
      for (const CurveUse& u : m.loop(loopId).uses)
        for (Id v : {m.curve(u.curve).start, m.curve(u.curve).end}) out.ofVertex[v] = sv.id;
  for (size_t k = 0; k < sv.subVertices.size(); ++k)
    for (Id curve : sv.subVertices[k].curves) out.subVertexOfCurve[curve] = {sv.id, k};
  out.list.push_back(sv);
}

}  // namespace

SuperVertices collapseSourcesAndTargets(const SweepContext& c) {
  SuperVertices out;
  for (bool source : {true, false})
    for (const auto& surfaces : surfacesConnectedByCurves(c.model, source ? c.sources : c.targets))
      addSuperVertex(c, source, surfaces, out);
  return out;
}

}  // namespace iastudio
