#pragma once
// Private: the fallback for a component the feasibility dive could not settle: an integer point
// from lp_solve's branch and bound (ilp.h), aiming at the goals in the sum sense (Tam and
// Armstrong's objective: the sum of deviations weighted by 1/goal), which is a good start for the
// neighbourhood search. Also a proof of infeasibility when lp_solve finds none.

#include <optional>
#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

struct LpPoint {
  std::optional<std::vector<long>> x;
  bool provedInfeasible = false;
};

[[nodiscard]] LpPoint lpSolvePoint(const SearchProblem& problem, const SearchLimits& limits);

/// The rounded optimum of the continuous relaxation (parity left out), with the same objective:
/// on rows like mapped faces' (near totally unimodular) mostly integral already, and near the
/// goals, so a good first value for every variable of a dive (feasibility_dive.h). Empty when
/// lp_solve finds none in time.
[[nodiscard]] std::vector<long> lpRelaxationHints(const SearchProblem& problem,
                                                  const SearchLimits& limits);

}  // namespace iastudio
