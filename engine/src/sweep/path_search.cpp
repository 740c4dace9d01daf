#include "sweep/path_search.h"

#include <algorithm>
#include <deque>
#include <map>
#include <set>

namespace iastudio {

std::optional<SweepPath> searchPath(const Model& m, const SweepGraph& graph,
                                    const SuperVertices& sv, const LinkingSets& sets,
                                    const SuperVertex& start, size_t subVertex,
                                    std::vector<std::string>& notes) {
  struct Parent {
    Id vertex = 0;  // previous vertex (0: start)
    Id curve = 0;   // curve walked to get here (0: a jump inside a super-vertex)
    int walk = 0;
  };
  std::map<Id, Parent> parent;
  std::deque<Id> queue;
  std::set<Id> startLoop;
  for (Id c : start.subVertices[subVertex].curves)
    startLoop.insert(m.curve(c).start), startLoop.insert(m.curve(c).end);
  for (Id v : startLoop) parent[v] = {}, queue.push_back(v);
  int reached = 0, lastEntered = 0;
  Id end = 0;
  while (!queue.empty() && reached == 0) {
    const Id v = queue.front();
    queue.pop_front();
    for (const SweepEdge& e : graph.edgesAt(v)) {
      if (parent.count(e.other)) continue;
      const int entered = graph.superVertexOf(e.other);
      if (entered == start.id) continue;  // blacked out
      parent[e.other] = {v, e.curve, e.walk};
      if (entered == 0) {
        queue.push_back(e.other);
        continue;
      }
      if (sv[entered].source != start.source) {
        reached = entered;
        end = e.other;
        break;
      }
      // Same kind: collapse the super-vertex and search on from all of it.
      lastEntered = entered;
      end = e.other;
      queue.push_back(e.other);
      for (Id w : sv.verticesOf(entered))
        if (!parent.count(w)) parent[w] = {e.other, 0, 0}, queue.push_back(w);
    }
  }
  SweepPath path;
  path.fromSuperVertex = start.id;
  path.fromSubVertex = static_cast<int>(subVertex) + 1;
  path.toSuperVertex = reached ? reached : lastEntered;
  path.blind = reached == 0;
  if (path.toSuperVertex == 0) {
    notes.push_back("loop " + std::to_string(subVertex + 1) + " of group " +
                    std::to_string(start.id) + " leads to no other source or target");
    return std::nullopt;
  }
  // A blind search ends where it entered the hole's bottom.
  if (path.blind) {
    for (const auto& [v, p] : parent)
      if (p.curve != 0 && graph.superVertexOf(v) == lastEntered) end = v;
  }
  for (Id v = end; parent.at(v).vertex != 0 || parent.at(v).curve != 0; v = parent.at(v).vertex) {
    const Parent& p = parent.at(v);
    if (p.curve != 0) path.steps.push_back({p.curve, p.walk, p.vertex, v});
    if (p.vertex == 0) break;
  }
  std::reverse(path.steps.begin(), path.steps.end());
  if (path.steps.empty()) return std::nullopt;
  for (Id s : m.curve(path.steps.front().curve).surfaces)
    if (auto it = sets.ofSurface.find(s); it != sets.ofSurface.end()) path.linkingSet = it->second;
  return path;
}

}  // namespace iastudio
