#pragma once
// Private: the lexicographic optimum level by level with each level's count kept as a row, for
// small parts where the level method (level_search.h) cannot settle a level: ties, such as many
// curves of goal 1 at 2 intervals, where some but not all of the entries at t can leave it and
// which of them stay is a choice later levels make. The level method can only keep "this entry
// at most t" per entry; this search keeps "at most C entries above t" as a row over indicator
// variables, which is what the ratio vector's prefix says.
//
// A point's sorted ratio vector starts with (t1 x c1, ..., ti x ci) exactly when, for each
// level l, at most C(l) = c1 + ... + cl entries are above t(l+1), and none above t1. Given such
// a prefix, the next value is the least t with a point having at most C entries above it
// (bisection between a floor and the current point's value, as in the level method), then its
// count the least c with at most C + c entries at or above it. Each question is one
// feasibility problem: the part's rows, every entry under t1 as domains, and per kept level an
// indicator y per entry that can exceed it (y = 0 keeps the entry's value in the range under
// the level: x + (a - lo) y >= a, x - (hi - b) y <= b) with sum y <= C, answered by a complete
// dive and, when the dive cannot decide, our strong branching on lp_solve's relaxation
// (strong_branching.h; the relaxation counts well). An undecided question ends the search
// unproved with the best point found.

#include <vector>

#include "solve/level_search.h"
#include "solve/lexicographic_search.h"
#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

struct CountedLevelLimits {
  SearchLimits limits;         ///< the whole search's deadline and interrupt
  long nodesPerCheck = 20000;  ///< each question's dive
  int diveMilliseconds = 100;  ///< and its time
  int lpMilliseconds = 1000;   ///< each question's strong branching, when the dive cannot decide
  /// lp_solve answers questions up to this size only (component_solver.cpp's kLpVariables).
  size_t lpVariables = 5000;
};

/// From `start` (a point of `problem`): Optimal with the lexicographic optimum, or Stopped with
/// the best point found (never worse than `start`). With `from`, where the level method stopped
/// with `start` its best point: the levels it settled are kept as its domains, not as rows.
[[nodiscard]] SearchResult countedLevelSearch(const SearchProblem& problem,
                                              const std::vector<long>& start,
                                              const CountedLevelLimits& limits,
                                              const LevelSearchState* from = nullptr);

}  // namespace iastudio
