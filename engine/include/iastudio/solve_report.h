#pragma once
// What a solve did, as JSON (`solve --json` and `solve-problem --json` carry it): the status,
// the time, the proved lower bound on the largest ratio, presolve's sizes before and after, and
// one entry per component after presolve.

#include <string>

#include "iastudio/solver.h"

namespace iastudio {

/// {"status", "seconds", "max_f", "proved_lower_bound", "interrupted",
///  "presolve": {"variables", "rows", "variables_after", "rows_after", "merged", "fixed",
///               "slacks", "rows_to_bounds", "duplicate_rows", "satisfied_rows"},
///  "components": [{"name", "vars", "rows", "vars_after", "rows_after", "status", "seconds",
///                  "max_f", "proved_lower_bound", "method", "reused"}]}
[[nodiscard]] std::string solveReportJson(const SolveResult& result);

}  // namespace iastudio
