#pragma once
// The quality measure of an assignment (Mitchell's "high fidelity"): per variable with a goal g,
// f = x/g at or above the goal and g/x below it (f >= 1, 1 at the goal, +infinity at x <= 0).
// Assignments compare by their ratios sorted in decreasing order, lexicographically: first the
// worst ratio, then the second worst, and so on.

#include <vector>

namespace iastudio {

/// One variable's ratio: x/g at or above the goal, g/x below it, +infinity at x <= 0.
[[nodiscard]] double goalRatio(double goal, long x);

/// The ratios in decreasing order (the order in which assignments compare).
[[nodiscard]] std::vector<double> sortedDecreasing(std::vector<double> ratios);

/// -1 when ratio a is smaller (better) than b, 1 when larger, 0 when equal within a relative
/// tolerance: one entry of compareRatioVectors.
[[nodiscard]] int compareRatios(double a, double b, double tolerance = 1e-9);

/// -1 when a is lexicographically smaller (better) than b, 1 when larger, 0 when equal within a
/// relative tolerance. A shorter vector that agrees with a longer one's start is smaller.
[[nodiscard]] int compareRatioVectors(const std::vector<double>& a, const std::vector<double>& b,
                                      double tolerance = 1e-9);

}  // namespace iastudio
