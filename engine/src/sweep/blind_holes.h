#pragma once
// Private: blind holes and the layer order of sources and targets (paper, "Blind Holes" and
// "Blind Holes and Many-to-Many Sweeps", Figure 11). A source super-vertex S that lies before a
// target super-vertex T along the sweep and overlaps it in plan (their projections along the
// sweep direction share area) must keep at least one layer between them, or the hole's bottom
// would pierce the opposite side: level(T) - level(S) >= 1 (eq. 6, "hole < outer", on integers).
// Rows every positive assignment satisfies are not written, nor rows implied by another (with
// coaxial holes from both sides the joint row implies each hole's own, Figure 11C).

#include <string>
#include <vector>

#include "iastudio/constraint.h"
#include "sweep/cycle_rows.h"
#include "sweep/linking_sets.h"
#include "sweep/super_vertices.h"
#include "sweep/sweep_context.h"

namespace iastudio {

/// The order rows (ids unset); notes name source/target pairs no linking surface connects.
[[nodiscard]] std::vector<ConstraintRow> layerOrderRows(const SweepContext& context,
                                                        const SuperVertices& superVertices,
                                                        const LinkingSets& linkingSets,
                                                        const LayerLevels& levels,
                                                        std::vector<std::string>& notes);

}  // namespace iastudio
