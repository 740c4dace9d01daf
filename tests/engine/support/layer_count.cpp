#include "support/layer_count.h"

#include <cmath>

namespace iastudio::test {

std::optional<std::string> layerClash(const Model& m, const std::vector<long>& x,
                                      std::map<Id, long>& level) {
  // Edges: (a, b, d) meaning level(b) = level(a) + d.
  std::vector<std::vector<std::pair<Id, long>>> adjacent(m.vertices().size() + 1);
  auto link = [&](Id a, Id b, long d) {
    adjacent[static_cast<size_t>(a)].push_back({b, d});
    adjacent[static_cast<size_t>(b)].push_back({a, -d});
  };
  for (const Curve& c : m.curves()) {
    if (std::abs(c.startTangent.z) > 0.999) {
      const bool down = c.endPoint.z < c.startPoint.z;
      link(down ? c.start : c.end, down ? c.end : c.start, x[static_cast<size_t>(c.id - 1)]);
    } else {
      link(c.start, c.end, 0);
    }
  }
  for (const Surface& f : m.surfaces()) {  // a horizontal face lies in one layer
    if (!f.planar || std::abs(f.planeNormal.z) < 0.999) continue;
    Id first = 0;
    for (Id loopId : f.loops)
      for (Id v : m.loop(loopId).vertices) {
        if (first) link(first, v, 0);
        first = first ? first : v;
      }
  }
  for (const Vertex& v : m.vertices()) {
    if (level.count(v.id)) continue;
    level[v.id] = 0;
    std::vector<Id> stack{v.id};
    while (!stack.empty()) {
      const Id a = stack.back();
      stack.pop_back();
      for (const auto& [b, d] : adjacent[static_cast<size_t>(a)]) {
        const long want = level[a] + d;
        if (!level.count(b)) {
          level[b] = want;
          stack.push_back(b);
        } else if (level[b] != want) {
          return "vertex " + std::to_string(b) + " is at layer " + std::to_string(level[b]) +
                 " and " + std::to_string(want);
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace iastudio::test
