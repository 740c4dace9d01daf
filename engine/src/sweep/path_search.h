#pragma once
// Private: the paper's breadth-first search ("Searching the Graph", "Blind Holes"). From one
// sub-vertex of a super-vertex the search runs over the sweep graph with the rest of its own
// super-vertex blacked out (so it cannot loop back and different sub-vertices give different
// paths); entering a super-vertex of the same kind (a source from a source) collapses it and
// goes on from all of it; it ends at the first super-vertex of the other kind. A search that
// never meets one is in a blind hole: it runs until the hole's bottom, the last super-vertex it
// entered, and its path is flagged blind.

#include <optional>
#include <string>
#include <vector>

#include "iastudio/sweep.h"
#include "sweep/linking_sets.h"
#include "sweep/sweep_graph.h"

namespace iastudio {

/// The edge path from sub-vertex `subVertex` (0-based) of `start`, or nullopt when it leads to
/// no other super-vertex (a note says so).
[[nodiscard]] std::optional<SweepPath> searchPath(const Model& model, const SweepGraph& graph,
                                                  const SuperVertices& superVertices,
                                                  const LinkingSets& linkingSets,
                                                  const SuperVertex& start, size_t subVertex,
                                                  std::vector<std::string>& notes);

}  // namespace iastudio
