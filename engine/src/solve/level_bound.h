#pragma once
// Private: a proved lower bound on a component's largest ratio, for answers the search could not
// prove optimal. Capping every ratio at t is a box on each variable (goal_ratios.h); when bound
// propagation finds that the rows cannot hold inside those boxes, no point has every ratio at
// or under t, so the optimum's largest ratio exceeds t. Such refutations are monotone in t, so a
// bisection between the variables' own floors and the best point's largest ratio finds the
// largest refuted cap. When the cap just under the best point's largest ratio is refuted, that
// largest ratio is proved optimal.

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

struct LevelBound {
  double value = 1;               ///< every point of the problem has its largest ratio >= value
  bool firstLevelProved = false;  ///< value equals the best point's largest ratio
};

[[nodiscard]] LevelBound provedLevelBound(const SearchProblem& problem, double bestLargest,
                                          const SearchLimits& limits);

}  // namespace iastudio
