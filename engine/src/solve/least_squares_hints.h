#pragma once
// Private: where a dive or a local search on a large part should start when lp_solve's
// relaxation is out of reach. The weighted least-squares point nearest every variable's best
// value that keeps every equality row in the reals (mapped faces, sweep rows), by conjugate
// gradients on the normal equations, then clamped to the domains and rounded. It ignores the
// inequalities and parities, so it is a hint, never an answer.

#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

/// One value per variable of `problem`; empty when the limits stopped the iteration.
[[nodiscard]] std::vector<long> leastSquaresHints(const SearchProblem& problem,
                                                  const SearchLimits& limits);

}  // namespace iastudio
