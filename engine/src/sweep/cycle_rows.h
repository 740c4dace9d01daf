#pragma once
// Private: the paper's first "Path Initialization" idea, made complete: "the sum of the weighted
// edges in any cycle in the graph must sum to be zero". A breadth-first spanning forest of the
// collapsed sweep graph gives every node a layer level (the weighted sum along its tree path
// from its component's root, a linear form in the curves); each curve off the tree closes one
// fundamental cycle, whose row says the two ends' levels differ by the curve's weight. These rows
// and the tree levels together say exactly that a layer index exists for every vertex.

#include <map>
#include <vector>

#include "iastudio/constraint.h"
#include "sweep/sweep_graph.h"
#include "sweep/sweep_rows.h"

namespace iastudio {

struct LayerLevels {
  std::map<long, LinearForm> ofNode;  ///< collapsed node (SweepGraph::node) -> its level
  std::map<long, long> componentOf;   ///< node -> the root of its tree
};

/// The forest's levels (roots at the super-vertices in id order, then lone vertices) and one
/// row per fundamental cycle (ids unset).
[[nodiscard]] LayerLevels spanningLevels(const Model& model, const SweepGraph& graph,
                                         const SuperVertices& superVertices,
                                         const ById<int>& curveWeight,
                                         std::vector<ConstraintRow>& cycleRows, Id volume);

}  // namespace iastudio
