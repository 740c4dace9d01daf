#pragma once
// A point a given share of the arc length along a display polyline (a curve's count anchors, a
// loop marker's place on its first curve).

#include <vector>

#include "iastudio/topology.h"

namespace iastudio::ui {

/// The point `fraction` (0-1) of the way along `line` by arc length; `fallback` when the line
/// has no length.
[[nodiscard]] Vec3 pointAlong(const std::vector<Vec3>& line, double fraction, const Vec3& fallback);

}  // namespace iastudio::ui
