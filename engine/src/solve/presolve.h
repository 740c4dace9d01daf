#pragma once
// Private: presolve, exact reductions of a problem before any search.
//  - fixed variables (lo = hi) are substituted into their rows;
//  - a row over one variable becomes its bounds (and, for a parity row, its parity);
//  - an equality over two variables with coefficients of equal size (x_a = x_b + c, the bulk of
//    mapped faces; x_a + x_b = c) merges them into one variable carrying both goals: an equality
//    class, each column an affine image of it (x_column = scale * X + offset, scale +-1);
//  - a goal-less column in a single row with coefficient +-1 (a slack) turns its row into a range;
//    with coefficient +-2 and an equality (Cubit's "-x1 - ... - xk + 2e = 0, e >= 2") into a
//    parity row "even, at least 2 lo(e)"; the slack's value is read back from its row at the end;
//  - duplicate rows are merged (their ranges intersected) and rows that the bounds already satisfy
//    are dropped;
//  - a goal-less variable that only helps its rows on its unbounded side (a lower-bounded row at a
//    positive coefficient, say) gets a bound there, past what every row needs at the others'
//    extremes.
// Every step but the last keeps exactly the same integer points (mapped through the classes); the
// last keeps a point under the bound for every point above it (its value two less), so optima and
// infeasibility carry over. What is left is split into components by the rows.

#include <optional>
#include <string>
#include <vector>

#include "iastudio/problem.h"
#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

/// How one of the problem's columns gets its value back.
struct ColumnSource {
  enum class Kind { Fixed, Class, Slack } kind = Kind::Fixed;
  long value = 0;  ///< Fixed
  int var = -1;    ///< Class: x = scale * X[var] + offset
  int scale = 1;
  long offset = 0;
  int row = -1;  ///< Slack: the problem row it is read back from
};

struct PresolveSizes {
  size_t variables = 0, rows = 0;    ///< before
  size_t classes = 0, rowsLeft = 0;  ///< after
  size_t fixed = 0, merged = 0, slacks = 0, singletonRows = 0, duplicateRows = 0, satisfiedRows = 0;
  size_t capped = 0;  ///< goal-less variables given a bound on their free side
};

struct Presolved {
  SearchProblem problem;                     ///< the classes and the rows left
  std::vector<std::vector<int>> rowOrigins;  ///< per row left: the problem rows it came from
  std::vector<std::vector<int>> varColumns;  ///< per class: its columns
  std::vector<ColumnSource> columns;         ///< per problem column
  bool infeasible = false;  ///< a contradiction was proved (a row or bound with no point)
  bool stopped = false;     ///< the limits stopped it: nothing else here is to be used
  std::vector<int> contradictionRows;  ///< problem rows of the contradiction (a hint, not minimal)
  PresolveSizes sizes;
};

/// With `limits`, stops (`stopped`) when they say stop: presolving 137,000 variables takes a
/// quarter of a second, more than a short time limit allows.
[[nodiscard]] Presolved presolve(const Problem& problem, const SearchLimits* limits = nullptr);

/// The problem's columns from values of the classes (one per variable of `presolved.problem`).
[[nodiscard]] std::vector<long> columnValues(const Problem& problem, const Presolved& presolved,
                                             const std::vector<long>& classValues);

/// "1690 variables, 424 rows -> 1266 classes, 424 rows (424 slacks, ...)".
[[nodiscard]] std::string describe(const PresolveSizes& sizes);

}  // namespace iastudio
