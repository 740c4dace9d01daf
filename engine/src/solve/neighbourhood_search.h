#pragma once
// Private: improvement of an integer point toward the lexicographic optimum by exact search on
// neighbourhoods (large neighbourhood search). The variable with the worst ratio and the
// variables it shares rows with (breadth first, a handful from each long row) are set free, the
// rest stay as they are, and the small problem left is solved exactly (lexicographic_search.h)
// for a strictly better point. Lexicographic order is compatible with union, so a better
// neighbourhood is a better point: every accepted move lowers the whole vector. A neighbourhood
// has 20 free variables (with the dependents they define); a variable given up is tried again
// once a move changes a row of its. This is how Mitchell's incremental assignment moves along
// integer null-space vectors, with the moves found exactly inside each neighbourhood.

#include <functional>
#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

struct NeighbourhoodStats {
  long moves = 0;     ///< improvements accepted
  long attempts = 0;  ///< neighbourhoods searched
};

/// Called with the point so far when the search stalls (a run of neighbourhoods with no move,
/// after a move since the last call); true ends the search (the caller proved the point optimal).
using StallCheck = std::function<bool(const std::vector<long>& x)>;

/// Improves x (a point of `problem`) in place until no neighbourhood improves, the limits stop
/// or `onStall` says the point is the optimum.
NeighbourhoodStats improveByNeighbourhoods(const SearchProblem& problem, std::vector<long>& x,
                                           const SearchLimits& limits,
                                           const StallCheck& onStall = {});

}  // namespace iastudio
