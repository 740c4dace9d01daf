#pragma once
// Private: the strategy for one component after presolve, cheapest exact method first.
//  1. no rows: every variable at its own best value (optimal);
//  2. the ideal point (every variable at its best) when the rows hold there (optimal);
//  3. parity rows only: the exact T-join (parity_join.h);
//  4. otherwise, or when 3 stops: a first point by the feasibility dive (feasibility_dive.h);
//     where no dive finds one, for small components the exact lexicographic branch and bound
//     (lexicographic_search.h, which also proves infeasibility), else lp_solve
//     (lp_feasibility.h) and the local search;
//  5. a proved lower bound on the largest ratio and better points by bisection (level_bound.h);
//     for components up to 150 variables the exact search from that point (small ones, up to
//     60, even with no time left: their proof costs microseconds); then neighbourhood search
//     toward the lexicographic optimum (neighbourhood_search.h); and, up to 300 variables, the
//     exact search again from the improved point, which can still prove it optimal.
// Every point returned keeps every row and domain of the component (checked).

#include <string>
#include <vector>

#include "iastudio/solver.h"
#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

struct ComponentOutcome {
  SolveStatus status = SolveStatus::Error;
  std::vector<long> x;          ///< one value per variable (empty without a point)
  double provedLowerBound = 1;  ///< on the component's largest ratio
  std::string method;           ///< how the answer was found (for reports)
  bool joined = false;          ///< decided by the parity join
};

struct ComponentOptions {
  bool parityJoin = true;
};

[[nodiscard]] ComponentOutcome solveComponent(const SearchProblem& component,
                                              const SearchLimits& limits,
                                              const ComponentOptions& options);

}  // namespace iastudio
