#pragma once
// Private: exact refutations of a component found before any integer program is built. Branch
// and bound cannot see them through its relaxations (an odd right-hand side over even
// coefficients has fractional LP points everywhere) and would search until the time limit, and
// the deletion filter would need tens of programs to name what these name at once.

#include <optional>
#include <vector>

#include "iastudio/problem.h"

namespace iastudio {

/// A set of rows and variable bounds (indices into the problem) that has no integer point.
struct Conflict {
  std::vector<int> rows, variables;
};

/// A row that refutes itself: the gcd of its coefficients (with 2 for an `even` row) does not
/// divide its right-hand side, or it fixes its single variable outside that variable's bounds.
[[nodiscard]] std::optional<Conflict> singleRowConflict(const Problem& problem,
                                                        const std::vector<int>& rows);

/// The component's equality rows with its fixed variables, eliminated exactly (reduction.h):
/// an inconsistent combination (0 = k) with the rows and fixed bounds it combines. Also checks
/// singleRowConflict. Components of more than 100 rows are left to the general method.
[[nodiscard]] std::optional<Conflict> equalityConflict(const Problem& problem,
                                                       const std::vector<int>& vars,
                                                       const std::vector<int>& rows);

}  // namespace iastudio
