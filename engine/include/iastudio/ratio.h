#pragma once
// The quality measure of an assignment (Mitchell's "high fidelity"): per variable with a goal g,
// f = x/g at or above the goal and g/x below it (f >= 1, 1 at the goal, +infinity at x <= 0).
// Assignments compare by their ratios sorted in decreasing order, lexicographically: first the
// worst ratio, then the second worst, and so on.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace iastudio {

// goalRatio and compareRatios are inline: the level search evaluates them for every open entry
// at every level (assembly-60x4: a fifth of its instructions were these two calls).

/// One variable's ratio: x/g at or above the goal, g/x below it, +infinity at x <= 0.
[[nodiscard]] inline double goalRatio(double goal, long x) {
  const double v = static_cast<double>(x);
  return x <= 0 ? std::numeric_limits<double>::infinity() : (v >= goal ? v / goal : goal / v);
}

/// The ratios in decreasing order (the order in which assignments compare).
[[nodiscard]] std::vector<double> sortedDecreasing(std::vector<double> ratios);

/// -1 when ratio a is smaller (better) than b, 1 when larger, 0 when equal within a relative
/// tolerance: one entry of compareRatioVectors.
[[nodiscard]] inline int compareRatios(double a, double b, double tolerance = 1e-9) {
  if (a == b) return 0;
  const double scale = std::max(1.0, std::max(std::abs(a), std::abs(b)));
  if (std::isinf(a) || std::isinf(b) || std::abs(a - b) > tolerance * scale) return a < b ? -1 : 1;
  return 0;
}

/// -1 when a is lexicographically smaller (better) than b, 1 when larger, 0 when equal within a
/// relative tolerance. A shorter vector that agrees with a longer one's start is smaller.
[[nodiscard]] int compareRatioVectors(const std::vector<double>& a, const std::vector<double>& b,
                                      double tolerance = 1e-9);

}  // namespace iastudio
