#pragma once
// Private: the paper's sweep graph ("Initial Graph Creation", "Final Graph Creation"): one sweep
// vertex per model vertex, one sweep edge per curve of the linking surfaces that does not bound
// a source or target, weighted +1/-1/0 along the sweep; super-vertices collapse the vertices of
// each source or target group into one node.

#include <map>
#include <set>
#include <vector>

#include "iastudio/by_id.h"
#include "sweep/super_vertices.h"
#include "sweep/sweep_context.h"

namespace iastudio {

struct SweepEdge {
  Id curve;
  Id other;  ///< vertex at the far end
  int walk;  ///< weight walking towards `other`
};

class SweepGraph {
 public:
  SweepGraph(size_t vertexCount, const SuperVertices& superVertices)
      : edges_(vertexCount, {}), superVertices_(&superVertices) {}

  /// The edges leaving vertex `v`.
  [[nodiscard]] const std::vector<SweepEdge>& edgesAt(Id v) const { return edges_[v]; }
  /// The graph's curves (each an edge).
  [[nodiscard]] const std::set<Id>& curves() const { return curves_; }
  /// Collapsed node of a vertex: -(super-vertex id) for a vertex on a source or target, the
  /// vertex id otherwise.
  [[nodiscard]] long node(Id v) const;
  /// The super-vertex holding vertex `v`, or 0.
  [[nodiscard]] int superVertexOf(Id v) const;

  void addEdge(Id curve, Id start, Id end, int weight);

 private:
  ById<std::vector<SweepEdge>> edges_;
  std::set<Id> curves_;
  const SuperVertices* superVertices_;
};

/// The collapsed graph of the sweep. @throws InputError for a curve that runs along the sweep
/// from a super-vertex back to itself.
[[nodiscard]] SweepGraph buildSweepGraph(const SweepContext& context,
                                         const SuperVertices& superVertices,
                                         const ById<int>& curveWeight);

}  // namespace iastudio
