#pragma once
// Why a curve did not get its goal: what holds it where the solver put it ("limited by" in the
// GUI's curve panel and in `solve --report`).
//
// Decision: the explanation is local and exact. The curve's better counts are one or two steps
// toward its goal (two: the next count of the same parity, which a paved face's even sum
// allows). For each such move of this curve alone, every row it would break and the curve's own
// bound it would cross are listed. On an optimal answer every better move is blocked (a free
// move would lower the ratio vector), so each curve away from its best count has at least one
// limit; which other curves would then have to give is the row's business, shown by its text.
// Non-overlap rows the solver adds while solving (submap_overlap.h) are not in the system's rows
// and are not listed.

#include <string>
#include <vector>

#include "iastudio/constraint_system.h"

namespace iastudio {

struct CurveLimit {
  int row = 0;      ///< the blocking row's id, 0 for the curve's own bound
  int step = 1;     ///< the move it blocks: +-1 or +-2 intervals
  std::string why;  ///< "upper bound 6", "an equality", "parity: the sum must stay even", ...
};

struct CurveLimits {
  Id curve = 0;
  long assigned = 0;
  double goal = 0;
  double ratio = 1;   ///< f at the assigned count
  int direction = 0;  ///< +1: more intervals would be better, -1: fewer, 0: at its best count
  std::vector<CurveLimit> limits;  ///< what blocks each better move; empty when direction is 0
  /// "curve 7: 4 intervals for goal 5.2 (f 1.3); 5 would break surface 4 (map, i): ..."
  [[nodiscard]] std::string text(const ConstraintSystem& system) const;
};

/// The limits of `curve` at the assignment `intervals` (one count per curve, by_id.h).
/// @throws Error for an unknown curve or an assignment of the wrong size.
[[nodiscard]] CurveLimits curveLimits(const ConstraintSystem& system,
                                      const std::vector<long>& intervals, Id curve);

}  // namespace iastudio
