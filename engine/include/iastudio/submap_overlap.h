#pragma once
// The paper's submap non-overlap rows ("There are additional constraints which enforce that the
// surface does not self-overlap in the i-j space. These constraints are added to the linear
// program dynamically, as they are violated.").

#include <optional>
#include <vector>

#include "iastudio/constraint.h"
#include "iastudio/surface_analysis.h"

namespace iastudio {

/// Where a submapped surface self-overlaps in i-j space under an assignment (intervals laid out
/// by curve id, see by_id.h): the violated row, else nullopt. Each loop is laid out twice, once
/// with the curves' lengths (the reference, which a valid surface does not overlap) and once with
/// the assigned intervals; two parallel uses of a loop that face each other in the reference must
/// keep their order, at least one interval apart. The row says that: s * (sum of the signed
/// intervals between them) >= 1. Overlaps between different loops (a hole against the outer
/// boundary) are not checked.
[[nodiscard]] std::optional<ConstraintRow> findSubmapOverlap(const Model& model,
                                                             const SurfaceAnalysis& analysis,
                                                             const std::vector<long>& intervals);

}  // namespace iastudio
