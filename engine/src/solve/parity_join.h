#pragma once
// Private: the exact lexicographic optimum of a component whose rows only ask for parity and a
// range (paved surfaces: `even` rows, and Cubit's "-x1 - ... - xk + 2e = 0" after presolve made
// its slack e a range), solved as a minimum-cost T-join instead of by branch and bound.
//
// Why it is exact: when every variable changes the parity of at most two rows, a variable is an
// edge between its rows (or to a free node when it has one), and the rows' parities only ask which
// variables leave their own best value for their best value of the other parity (each member's
// ratio is unimodal, so that is the nearest value of the other parity on the better side). The
// rows whose sum is odd at the ideal point form T; the variables that move form a T-join.
// Weighting each move by the change it makes to sum_j W(level of f_j), over every goal of the
// variable, with W growing fast enough across the distinct ratio values that the sum orders ratio
// vectors exactly as the lexicographic comparison does, the cheapest T-join (shortest paths
// between T's rows, then a minimum-weight perfect matching, Edmonds & Johnson) is the
// lexicographic optimum of the parity rows alone. The rows' ranges are then checked: when they
// hold, the point is optimal for the whole component. When a row's sum is out of range, branch
// and bound on that row (some variable must move the sum back: one child per variable, earlier
// ones held) with the same exact relaxation at every node, best first, proves the optimum; a
// component of another shape, or a tree that grows past its node limit, goes to the caller.
// Weights are exact integers (64 bits up to 512, chosen by the size they need); LEMON's blossom
// algorithm does the matching and stays inside parity_join.cpp. Beyond 512 bits (thousands of
// distinct ratios, e.g. goals that all differ) the weights become f^a with a chosen so the largest
// ratio weighs about a million, and each odd row pairs only with its 24 nearest (a maximum
// matching, leftovers paired greedily): a good first join fast, whose improving cycles are then
// cancelled in the exact order (join_cycles.h). With no ratio one move adds tied (within the
// tolerance) to one another move removes, no improving cycle left proves the join optimal;
// otherwise it is reported as Stopped, and the general method improves it and bounds its
// largest ratio.

#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

enum class ParityJoinStatus {
  NotApplicable,  ///< not a parity-only component: use the general method
  Optimal,        ///< x is the component's lexicographic optimum
  Stopped,        ///< node limit or deadline: x is the best point found, not proved
  Infeasible,     ///< proved: no point
  NoPoint,        ///< stopped before the first point
};

struct ParityJoinResult {
  ParityJoinStatus status = ParityJoinStatus::NotApplicable;
  std::vector<long> x;  ///< one value per variable
};

/// Whether every row of the problem is a parity row and every variable is odd in at most two.
[[nodiscard]] bool parityJoinApplies(const SearchProblem& problem);

[[nodiscard]] ParityJoinResult solveParityJoin(const SearchProblem& problem,
                                               const SearchLimits& limits);

}  // namespace iastudio
