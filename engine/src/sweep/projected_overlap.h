#pragma once
// Private: area where two sets of surfaces overlap when projected along a direction.

#include <vector>

#include "iastudio/topology.h"

namespace iastudio {

/// Area of the intersection of the projections (onto the plane normal to `direction`) of the
/// surfaces `a` and of the surfaces `b`, each surface taken as its loops' polygons.
[[nodiscard]] double projectedOverlapArea(const Model& model, const std::vector<Id>& a,
                                          const std::vector<Id>& b, Vec3 direction);

}  // namespace iastudio
