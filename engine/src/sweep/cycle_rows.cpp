#include "sweep/cycle_rows.h"

#include <deque>
#include <set>

namespace iastudio {

LayerLevels spanningLevels(const Model& m, const SweepGraph& graph, const SuperVertices& sv,
                           const ById<int>& curveWeight, std::vector<ConstraintRow>& cycleRows,
                           Id volume) {
  LayerLevels out;
  std::map<long, LinearForm>& level = out.ofNode;
  std::set<Id> treeCurves;
  std::vector<long> roots;
  for (const SuperVertex& s : sv.list) roots.push_back(-s.id);
  for (const Vertex& v : m.vertices()) roots.push_back(v.id);
  for (long root : roots) {
    if (level.count(root)) continue;
    if (root > 0 && (graph.superVertexOf(static_cast<Id>(root)) != 0 ||
                     graph.edgesAt(static_cast<Id>(root)).empty()))
      continue;
    level[root] = {};
    out.componentOf[root] = root;
    std::deque<long> queue{root};
    while (!queue.empty()) {
      const long n = queue.front();
      queue.pop_front();
      const std::vector<Id> vertices =
          n < 0 ? sv.verticesOf(static_cast<int>(-n)) : std::vector<Id>{static_cast<Id>(n)};
      for (Id v : vertices)
        for (const SweepEdge& e : graph.edgesAt(v)) {
          const long to = graph.node(e.other);
          if (level.count(to)) continue;
          LinearForm f = level[n];
          if (e.walk != 0) f[e.curve] += e.walk;
          level[to] = f;
          out.componentOf[to] = root;
          treeCurves.insert(e.curve);
          queue.push_back(to);
        }
    }
  }
  for (Id c : graph.curves()) {
    if (treeCurves.count(c)) continue;
    const Curve& curve = m.curve(c);
    LinearForm f = level[graph.node(curve.start)];
    f[c] += curveWeight[c];
    for (const auto& [k, v] : level[graph.node(curve.end)]) f[k] -= v;
    cycleRows.push_back(volumeRow(f, Sense::Equal, 0, RowKind::SweepCycle, volume,
                                  "cycle through " + displayName(EntityKind::Curve, c)));
  }
  return out;
}

}  // namespace iastudio
