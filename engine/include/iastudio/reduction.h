#pragma once
// Exact Gaussian elimination of the equality rows (paper, "Interval Assignment": "A Gaussian
// elimination step reduces the constraints to a minimal spanning set"). Arithmetic is
// fraction-free on integers (each combined row is divided by the gcd of its entries), never
// floating point, so a redundant row is recognised exactly and an inconsistent system (0 = k)
// is proved, with the original rows that combine into it.

#include <string>
#include <vector>

#include "iastudio/constraint.h"

namespace iastudio {

struct Reduction {
  int equalityRows = 0;          ///< rows considered (Equal rows, plus fixed curves)
  std::vector<int> independent;  ///< ids of the rows kept: a minimal spanning subset, in order
  std::vector<int> redundant;    ///< ids of the rows implied by earlier ones
  /// When inconsistent: the ids of the rows whose combination reads 0 = k (k != 0), and k.
  std::vector<int> conflict;
  long conflictValue = 0;
  std::string conflictText;  ///< the conflicting rows' readable forms, one per line

  [[nodiscard]] bool consistent() const { return conflict.empty(); }
};

/// Reduces the Equal rows of `rows` in their order (earlier rows are preferred as pivots, so
/// surface rows come before volume rows). `extra` rows (e.g. fixed curves, "curve 7 fixed = 3")
/// join the elimination after `rows`; give them ids that do not clash.
/// @throws Error when coefficients outgrow 64 bits (never seen on real models).
[[nodiscard]] Reduction reduceEqualities(const std::vector<ConstraintRow>& rows,
                                         const std::vector<ConstraintRow>& extra = {});

}  // namespace iastudio
