#pragma once
// The rows a surface's meshing scheme asks of its boundary intervals (paper, "Surface Interval
// Constraints"), and the user's loop minimum.

#include <vector>

#include "iastudio/constraint.h"
#include "iastudio/settings.h"
#include "iastudio/surface_analysis.h"

namespace iastudio {

/// The rows of one analysed surface (its scheme's rows and its loop minimum), numbered from
/// `firstId`. Trivially true rows (every coefficient cancels, as for a seam) are dropped.
/// Without `schemeRows` only the loop minimum is written (a swept volume's target).
///   map/submap: per loop, sum(+i) = sum(-i) and sum(+j) = sum(-j)       (paper eqs. 3, 4)
///   pave: the sum over all loops is even and at least 4 (one Even row; a seam, walked twice,
///         counts twice)
///   triprimitive: the sum is even and at least 6; each side <= the other two - 2
///   loop minimum m: each loop's sum >= m
[[nodiscard]] std::vector<ConstraintRow> surfaceRows(const Model& model,
                                                     const SurfaceAnalysis& analysis,
                                                     const SurfaceSettings* settings, int firstId,
                                                     bool schemeRows = true);

}  // namespace iastudio
