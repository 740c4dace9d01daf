#pragma once
// An independent layer count for models extruded along z, from geometry alone (no sweep labels):
// what the property tests judge interval assignments by.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "iastudio/topology.h"

namespace iastudio::test {

/// Gives every vertex a layer index: a vertical curve (by its tangent) spans its intervals,
/// every other curve and every horizontal planar face stays in one layer. Returns a description
/// of the first vertex that would need two layers, or nullopt (then `level` holds the layers).
[[nodiscard]] std::optional<std::string> layerClash(const Model& m, const std::vector<long>& x,
                                                    std::map<Id, long>& level);

}  // namespace iastudio::test
