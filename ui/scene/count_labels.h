#pragma once
// Where each curve's interval count may be drawn: points beside the curve, off the model, tried
// in order by the label layer (label_layer.h), which draws the count at the first one the depth
// buffer shows and where it covers no other text.

#include <vector>

#include "iastudio/topology.h"

namespace iastudio::ui {

/// The count's places for each curve (by curve id - 1): its midpoint, then the points a quarter
/// and three quarters along it, each lifted by `lift` off the model along the outward bisector
/// of the curve's surfaces there (between two volumes of an assembly, where the normals cancel,
/// on the curve). On the curve itself the count was dropped by the depth test wherever the sweep
/// overlay draws a path tube along the curve, and on curved faces it fought the surfaces beside
/// it; loop markers sit a quarter along their first curve (sweep_overlay.h), and the lift keeps
/// the count clear of them. The two further places show the count of a curve whose middle is
/// hidden (behind a boss, under a marker) while the rest of it is in view.
[[nodiscard]] std::vector<std::vector<Vec3>> countAnchors(const Model& model, double lift);

}  // namespace iastudio::ui
