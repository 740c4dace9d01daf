#pragma once
// Private: surfaces connected through shared curves (super-vertices and linking sets are both
// such groups).

#include <set>
#include <vector>

#include "iastudio/topology.h"

namespace iastudio {

/// The surfaces of `members` connected through shared curves: each group sorted, groups in
/// order of their smallest surface.
[[nodiscard]] std::vector<std::vector<Id>> surfacesConnectedByCurves(const Model& model,
                                                                     const std::set<Id>& members);

}  // namespace iastudio
