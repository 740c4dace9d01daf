#pragma once
// Private: whether a surface's submap can hold at all. Its i and j rows per loop, with the
// non-overlap rows they lead to (submap_overlap.h), can contradict each other when the labels do
// not fit the geometry (seen on random parts: "curve 4 + curve 5 + curve 9 + curve 10 = curve 12"
// against "curve 4 + curve 9 + curve 10 >= curve 12 + 1"); such a face is no submap, whatever
// the rest of the model asks, and falls back to the next scheme with the reason.

#include <optional>
#include <string>

#include "iastudio/surface_analysis.h"
#include "iastudio/topology.h"

namespace iastudio {

/// The face's own submap rows are solved alone (positive integers, goals from the curve lengths),
/// adding each non-overlap row the answer violates, until an answer has none (the submap can
/// hold: nullopt) or the rows are proved to have no point (the rows that conflict, "; "-joined).
/// Undecided within its small budget: nullopt (the face stays a submap, the model solve decides).
[[nodiscard]] std::optional<std::string> submapCannotHold(const Model& model,
                                                          const SurfaceAnalysis& analysis);

}  // namespace iastudio
