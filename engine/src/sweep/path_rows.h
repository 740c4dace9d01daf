#pragma once
// Private: the paper's "Constraint Formulation": the weighted sum of the intervals along every
// edge path between one source and one target super-vertex is the same, so paths joining the
// same two super-vertices are chained (P1 = P2, P2 = P3, ...); a path walked from the target end
// counts with the opposite sign.

#include <vector>

#include "iastudio/constraint.h"
#include "iastudio/sweep.h"

namespace iastudio {

/// One row per consecutive pair of paths between the same two super-vertices (ids unset).
[[nodiscard]] std::vector<ConstraintRow> chainedPathRows(const std::vector<SweepPath>& paths,
                                                         const std::vector<LinkingSet>& sets,
                                                         Id volume);

}  // namespace iastudio
