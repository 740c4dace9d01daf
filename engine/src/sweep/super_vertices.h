#pragma once
// Private: the paper's collapse ("Final Graph Creation"): each group of source (or target)
// surfaces sharing curves becomes one super-vertex, holding every sweep vertex on it; the loops
// of its remaining (boundary) curves are its sub-vertices, where the path searches start
// ("Searching the Graph").

#include <map>
#include <utility>
#include <vector>

#include "iastudio/sweep.h"
#include "sweep/sweep_context.h"

namespace iastudio {

struct SuperVertices {
  std::vector<SuperVertex> list;  ///< id N at position N - 1: sources first, then targets
  std::map<Id, int> ofVertex;     ///< model vertex -> the super-vertex holding it
  /// Boundary curve -> (super-vertex id, 0-based sub-vertex index).
  std::map<Id, std::pair<int, size_t>> subVertexOfCurve;

  [[nodiscard]] const SuperVertex& operator[](int id) const {
    return list.at(static_cast<size_t>(id - 1));
  }
  /// The model vertices a super-vertex holds.
  [[nodiscard]] std::vector<Id> verticesOf(int id) const;
};

/// The super-vertices of the designated sources and targets. The outer sub-vertex of each is the
/// loop with the largest extent across the sweep direction.
[[nodiscard]] SuperVertices collapseSourcesAndTargets(const SweepContext& context);

}  // namespace iastudio
