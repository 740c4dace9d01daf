#pragma once
// Private: the paper's "Gaussian elimination step" made a search aid. The equality rows are
// brought to reduced row echelon form with unit pivots only (a pivot coefficient of +-1 keeps
// every other variable's integer values mapping to integer values of the pivot), eliminating
// each pivot from every other row. Each pivot is then a dependent variable: it appears in one
// row, its defining row, with the free variables only; the searches branch on free variables
// and propagation settles the dependents, so no choice can break an equality through a chain of
// others. Pivots are chosen to keep fill low (fewest rows first).
//
// The original rows are kept as well, as redundant copies (they give propagation direct bounds).
// Only the eliminated rows define dependents: a dependent appears in its defining row and in the
// copies of the rows it came from.
//
// A parity row "sum in [lo, hi], sum = r (mod 2)" first becomes the equality sum - 2k = r with
// a new integer variable k in [ceil((lo - r) / 2), floor((hi - r) / 2)] (as Cubit writes paved
// faces); eliminated like any equality, its parity then holds by construction and only ranges
// are left to search. The result is an equivalent system over the same variables followed by
// those new ones (no goals): a point of the problem extends to exactly one point of it.

#include <cstddef>
#include <vector>

#include "solve/search_problem.h"

namespace iastudio {

struct Eliminated {
  SearchProblem problem;  ///< the problem's variables, then one per parity row; equivalent rows
  size_t originalVariables = 0;  ///< how many of problem.vars are the problem's own
  std::vector<char> dependent;   ///< per variable: a pivot, settled by its defining row
  bool infeasible = false;       ///< the equalities combine into 0 = k (k != 0): no point
};

/// Rows longer than this are pivoted on only after the shorter ones (fewer, long rows fill every
/// row they touch: dearer propagation in a dive, but fewer equalities left to search).
constexpr size_t kShortPivotRow = 16;

/// Without `keepOriginalRows` only the eliminated rows are returned (each dependent then appears
/// in its defining row alone). Rows still longer than `longestPivotRow` when their turn comes
/// stay equalities over the free variables.
[[nodiscard]] Eliminated eliminateEqualities(const SearchProblem& problem,
                                             bool keepOriginalRows = true,
                                             size_t longestPivotRow = kShortPivotRow);

/// A point of `problem` with the values of the new variables (each parity row's k) appended.
[[nodiscard]] std::vector<long> extendPoint(const SearchProblem& problem,
                                            const std::vector<long>& x);

}  // namespace iastudio
