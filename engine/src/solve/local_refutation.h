#pragma once
// Private: a box refuted by the rows near where its point must change, alone.
//
// A level search's box (level_search.h) asks for the current point's top entries below their
// level. Where no such point exists, the reason is mostly a few rows around those entries (a
// mapped chain from the capped curve to a fixed one, a paved face's parity): a dive over the
// whole part wanders over thousands of unrelated choices before its tree is exhausted
// (assembly-120x6's 2,461-class part: 20,000 nodes, 2.8 s, undecided). Any subset of the rows is
// a relaxation of the box, so a subset with no integer point proves the box empty. The subsets
// tried are breadth-first neighbourhoods of the variables the point has outside the box, of a
// few dozen to a few hundred variables, each with every row that lies wholly inside it, searched
// to exhaustion by a dive; a neighbourhood with a point says nothing, and the next is larger.

#include <utility>
#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

class LocalRefutation {
 public:
  explicit LocalRefutation(const SearchProblem& problem);

  /// Whether the rows near `seeds` (variables of the problem), in domains `box` (one per
  /// variable), alone have no integer point: a proof that `box` has none. False proves nothing.
  [[nodiscard]] bool refuted(const std::vector<std::pair<long, long>>& box,
                             const std::vector<int>& seeds, const SearchLimits& limits);

 private:
  const SearchProblem& p_;
  std::vector<size_t> rowsStart_;  ///< per variable, its rows: rows_[rowsStart_[v] ...]
  std::vector<int> rows_;
  std::vector<int> local_;  ///< per variable: its number in the neighbourhood, -1 outside
  std::vector<char> rowSeen_;
};

}  // namespace iastudio
