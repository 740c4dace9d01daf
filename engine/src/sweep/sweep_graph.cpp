#include "sweep/sweep_graph.h"

namespace iastudio {

long SweepGraph::node(Id v) const {
  const int s = superVertexOf(v);
  return s ? -s : v;
}

int SweepGraph::superVertexOf(Id v) const {
  const auto it = superVertices_->ofVertex.find(v);
  return it == superVertices_->ofVertex.end() ? 0 : it->second;
}

void SweepGraph::addEdge(Id curve, Id start, Id end, int weight) {
  edges_[start].push_back({curve, end, weight});
  edges_[end].push_back({curve, start, -weight});
  curves_.insert(curve);
}

SweepGraph buildSweepGraph(const SweepContext& c, const SuperVertices& sv,
                           const ById<int>& curveWeight) {
  SweepGraph graph(c.model.vertices().size(), sv);
  std::set<Id> linkingCurves;
  for (Id s : c.linking)
    for (Id loopId : c.model.surface(s).loops)
      for (const CurveUse& u : c.model.loop(loopId).uses) linkingCurves.insert(u.curve);
  for (Id id : linkingCurves) {
    if (c.onSourceOrTarget(id)) continue;  // inside a super-vertex
    const Curve& curve = c.model.curve(id);
    const int w = curveWeight[id];
    if (w != 0 && graph.node(curve.start) == graph.node(curve.end))
      c.fail(displayName(EntityKind::Curve, id) +
             " runs along the sweep from a super-vertex back to itself");
    graph.addEdge(id, curve.start, curve.end, w);
  }
  return graph;
}

}  // namespace iastudio
