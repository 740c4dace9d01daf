#pragma once
// Private: a first integer point of a large component, fast. Depth-first search with bound
// propagation (domain_propagation.h) over the variables in a fixed breadth-first order of the
// row graph (so the rows near a choice fill up and propagation settles their last variables),
// each variable first at its best value for its goals, then the sides below and above. Each
// variable costs one pass over its rows, so a search that never backtracks is linear; the
// backtrack budget bounds the rest. A search that exhausts its tree proves there is no point.

#include <functional>
#include <utility>

#include "solve/domain_propagation.h"
#include "solve/equality_elimination.h"
#include "solve/lexicographic_search.h"

namespace iastudio {

/// Status Optimal here means "a point was found" (best holds it); Infeasible is a proof.
[[nodiscard]] SearchResult feasibilityDive(const SearchProblem& problem,
                                           const SearchLimits& limits);

/// The same on a problem whose equalities are eliminated already, with every ratio capped at
/// `cap` (infinity: no cap): the dive for a point whose largest ratio is at most `cap`.
/// With `hints` (a value per variable of the problem, e.g. a rounded LP point), each variable
/// first tries the value nearest its hint instead of its best value for its goals.
/// With `pause`, once the dive has taken `pause->after` nodes without an answer it calls
/// `pause->then` (once); true stops it there, Stopped (the caller found its point another way),
/// false goes on where it was: a long dive need not be started again after a try elsewhere.
struct DivePause {
  long after = 0;
  std::function<bool()> then;
};
[[nodiscard]] SearchResult feasibilityDive(const Eliminated& problem, double cap,
                                           const SearchLimits& limits,
                                           const std::vector<long>* hints = nullptr,
                                           const DivePause* pause = nullptr);

/// The same (uncapped) from `root`, a propagator over `problem.problem` that the caller has
/// restricted to its box and propagated: a search that keeps one propagator for many boxes
/// (level_search.h) saves making and propagating one anew per dive, a fifth of a dive's time on
/// random parts of 800 variables. The propagator is back at its state on return.
[[nodiscard]] SearchResult feasibilityDive(const Eliminated& problem, Propagator& root,
                                           const SearchLimits& limits,
                                           const std::vector<long>* hints = nullptr,
                                           const DivePause* pause = nullptr);

}  // namespace iastudio
