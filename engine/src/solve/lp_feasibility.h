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

/// With `firstPoint` the search stops at its first integer point: what a question "is there a
/// point in this box?" needs (the level method's boxes), often far sooner than the best one;
/// strong_branching.h searches then, not lp_solve's branch and bound.
[[nodiscard]] LpPoint lpSolvePoint(const SearchProblem& problem, const SearchLimits& limits,
                                   bool firstPoint = false);

struct LpRelaxation {
  std::vector<long> hints;  ///< empty when lp_solve found no optimum in time
  bool infeasible = false;  ///< not even the continuous relaxation has a point
};

/// The rounded optimum of the continuous relaxation (parity left out), with the same objective:
/// on rows like mapped faces' (near totally unimodular) mostly integral already, and near the
/// goals, so a good first value for every variable of a dive (feasibility_dive.h). An infeasible
/// relaxation proves the integer problem infeasible, which bounds propagation cannot do when the
/// variables are unbounded (x5 = x12 - x4 - x9 - x10 and x4 + x9 + x10 >= x12 + 1 leave
/// x5 <= -1 only in combination), as lpSolvePoint's proof is trusted (small integer data).
[[nodiscard]] LpRelaxation lpRelaxation(const SearchProblem& problem, const SearchLimits& limits);

}  // namespace iastudio
