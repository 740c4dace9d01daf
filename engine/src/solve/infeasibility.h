#pragma once
// Private: why a part of a problem has no integer point, as an irreducible set of its rows and
// bounds (deletion filter, common/deletion_filter.h). The oracle asks the solver's own exact
// methods whether a subset still has no point: presolve, then per component the exact or the
// dive search with a node budget (a subset they cannot decide keeps its member, so the set
// returned always has no point). Exact refutations come first (refutation.h): a row that refutes
// itself, or equalities that combine with fixed values into 0 = k, are named without a filter.

#include <vector>

#include "iastudio/problem.h"
#include "solve/refutation.h"
#include "solve/search_limits.h"

namespace iastudio {

/// Whether the rows `rows` of `problem` (with the bounds of the columns not in `relaxed`) are
/// proved to have no integer point. Undecided within the limits: false.
[[nodiscard]] bool provedInfeasible(const Problem& problem, const std::vector<int>& rows,
                                    const std::vector<char>& relaxed, const SearchLimits& limits);

/// The conflict of `rows` (an infeasible part of the problem over `columns`): rows last first,
/// then bounds first to last, as in the deletion filter.
[[nodiscard]] Conflict explainInfeasibility(const Problem& problem, const std::vector<int>& columns,
                                            const std::vector<int>& rows,
                                            const SearchLimits& limits);

}  // namespace iastudio
