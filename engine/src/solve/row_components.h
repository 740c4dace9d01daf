#pragma once
// Private: a problem cut into the pieces its rows connect, each with its own numbering, so a
// search on one piece never backtracks over another's choices; and the rows that cannot join
// pieces because the domains alone keep them.

#include <vector>

#include "solve/search_problem.h"

namespace iastudio {

struct RowComponent {
  std::vector<int> vars;  ///< the problem's variables, in order; local variable i is vars[i]
  std::vector<int> rows;  ///< the problem's rows, in order; local row i is rows[i]
  SearchProblem problem;  ///< the piece over its local variables
};

[[nodiscard]] std::vector<RowComponent> rowComponents(const SearchProblem& problem);

/// Whether some point of the row's variables' domains breaks it (a parity row always may).
[[nodiscard]] bool mayBreak(const SearchProblem& problem, const SearchRow& row);

/// The problem without the rows its domains alone keep (a paved face's "at least 4" over four
/// curves of at least 1): they join pieces that are independent in fact.
[[nodiscard]] SearchProblem withoutUnbreakableRows(const SearchProblem& problem);

}  // namespace iastudio
