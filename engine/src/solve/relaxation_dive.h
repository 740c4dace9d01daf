#pragma once
// Private: integer points near a point of the continuous relaxation (relaxation_point.h). The
// mapped rows are close to totally unimodular, so integer points lie next to relaxed ones:
// dives on the eliminated system with each of the problem's variables kept within `width` of
// its relaxed value's floor and ceiling (widths 1, 2 and 3 in turn, each on a node budget by
// size), every variable first at its rounded value. On assembly-250x8's 6,821-variable part
// under a cap of 2.31 (the proved floor is 2.30; the capped dives alone reached 2.72) the box
// of width 2 holds a point found in 2,500 nodes, where the width-1 box thrashes.

#include <optional>
#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

/// A point of `problem` with every goal's ratio at most `cap`, or none. `relaxed` has a value
/// per variable of `problem`. Rows that no point of the box can break are left out of the
/// dives, and the rest cut into pieces by rows, each piece eliminated and searched alone.
[[nodiscard]] std::optional<std::vector<long>> relaxationDive(const SearchProblem& problem,
                                                              const std::vector<double>& relaxed,
                                                              double cap,
                                                              const SearchLimits& limits);

}  // namespace iastudio
