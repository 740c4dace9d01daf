#pragma once
// Private: the exact lexicographic optimum of a small search problem by branch and bound.
//
// Each node propagates the rows (domain_propagation.h); its bound is the union of every
// variable's best ratios within its domain (goal_ratios.h). That union is no worse than any
// completion's ratios, and lexicographic order is compatible with union (F + A < F + B exactly
// when A < B), so a node whose bound is not better than the incumbent holds nothing better. The
// incumbent also caps every domain: a better point keeps every ratio at or under its worst.
// Branching takes the variable whose best ratio is largest (the one most likely to decide the
// top of the vector) at its best value, then the side below and the side above it, the better
// first. A search that runs out of nodes or time keeps its best point, unproved.

#include <optional>
#include <vector>

#include "solve/equality_elimination.h"
#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

enum class SearchStatus {
  Optimal,     ///< the tree is exhausted: `best` is optimal (or there is no point at all)
  Infeasible,  ///< exhausted without a point (and no incumbent was given)
  Stopped,     ///< limits reached: `best` is the best point found, if any
};

struct SearchResult {
  SearchStatus status = SearchStatus::Stopped;
  std::optional<std::vector<long>> best;
  bool improved = false;  ///< best is not the incumbent given
  long nodes = 0;
};

/// With an incumbent, only strictly better points are sought and `best` starts as it.
[[nodiscard]] SearchResult lexicographicSearch(const SearchProblem& problem,
                                               const SearchLimits& limits,
                                               const std::vector<long>* incumbent = nullptr);

/// The same on a problem already in eliminated form (equality_elimination.h), for callers that
/// hold one: a sub-problem of an eliminated system is one, and eliminating it again would only
/// copy every row. The incumbent holds the problem's own variables.
[[nodiscard]] SearchResult lexicographicSearch(Eliminated reduced, const SearchLimits& limits,
                                               const std::vector<long>* incumbent = nullptr);

/// The sorted ratios of every variable of `problem` at x.
[[nodiscard]] std::vector<double> problemRatios(const SearchProblem& problem,
                                                const std::vector<long>& x);

}  // namespace iastudio
