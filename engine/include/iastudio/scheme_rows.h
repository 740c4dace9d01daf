#pragma once
// The rows a surface's meshing scheme asks of its boundary intervals (paper, "Surface Interval
// Constraints"), and the user's loop minimum.

#include <vector>

#include "iastudio/constraint.h"
#include "iastudio/settings.h"
#include "iastudio/surface_analysis.h"

namespace iastudio {

/// How a face gets its quads, which decides its rows.
enum class FaceMeshing {
  ByScheme,      ///< its own scheme meshes it (sources, linking faces, faces of no sweep)
  ByProjection,  ///< a sweep target: the sweep brings its mesh; its own scheme adds no rows
};

/// The rows of one analysed surface, numbered from `firstId`. Trivially true rows (every
/// coefficient cancels, as for a seam) are dropped.
///   map/submap: per loop, sum(+i) = sum(-i) and sum(+j) = sum(-j)       (paper eqs. 3, 4)
///   pave: the sum over all loops is even and at least 4 (one Even row; a seam, walked twice,
///         counts twice)
///   triprimitive: the sum is even and at least 6; each side <= the other two - 2
///   ByProjection (a target): the sum over all loops is even and at least 4, whatever the scheme
///   loop minimum m: each loop's sum >= m
/// Why every quad face needs an even boundary (the handshake argument): each quad has 4 edge
/// sides, each interior edge is a side of 2 quads and each boundary edge of 1, so
/// 4 * quads = 2 * interior + boundary and the boundary count is even, however the quads are
/// made; a disc needs at least 4 (one quad). A target's boundary is not always the projection of
/// one source's (blind holes that open onto the target, several sources onto one target), so the
/// row is written for every target; where other rows imply it, the solver's presolve finds it a
/// duplicate once the mapped sides are merged (docs/paper.md).
[[nodiscard]] std::vector<ConstraintRow> surfaceRows(const Model& model,
                                                     const SurfaceAnalysis& analysis,
                                                     const SurfaceSettings* settings, int firstId,
                                                     FaceMeshing meshing = FaceMeshing::ByScheme);

}  // namespace iastudio
