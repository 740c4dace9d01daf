#pragma once
// The quality picture of an assignment: how many curves have each ratio f of assigned intervals
// to goal (ratio.h), in bins fine near 1 and coarse far from it, each split into the curves with
// more intervals than their goal and the rest. The GUI's Quality dock and `solve --report` draw
// the same bins.

#include <string>
#include <vector>

#include "iastudio/constraint_system.h"

namespace iastudio {

struct RatioBin {
  double lo = 1;           ///< f at least this
  double hi = 0;           ///< and below this; 0 for the last bin, open above
  std::vector<Id> curves;  ///< ascending
  int coarser = 0;         ///< how many have more intervals than their goal
};

/// Lower edges of the bins: 1, 1.05, 1.1, 1.2, 1.35, 1.5, 2, 3.
[[nodiscard]] const std::vector<double>& ratioBinEdges();

/// Every curve of `system` in the bin of its f at `intervals` (one count per curve, by_id.h);
/// the bins are all there and empty when `intervals` does not hold one count per curve.
[[nodiscard]] std::vector<RatioBin> ratioHistogram(const ConstraintSystem& system,
                                                   const std::vector<long>& intervals);

/// "1.2-1.35", or ">= 3" for the last bin.
[[nodiscard]] std::string ratioBinLabel(const RatioBin& bin);

}  // namespace iastudio
