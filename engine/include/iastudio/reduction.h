#pragma once
// Exact Gaussian elimination of equality rows (paper, "Interval Assignment": "A Gaussian
// elimination step reduces the constraints to a minimal spanning set"). Arithmetic is
// fraction-free on integers (each combined row is divided by the gcd of its entries), never
// floating point, so a redundant row is recognised exactly and an inconsistent system (0 = k)
// is proved, with the original rows that combine into it.
//
// It works on plain sparse rows, so the constraint system (rows over curve ids) and the solver
// (rows over problem columns) share it; neither knows the other's types.

#include <string>
#include <utility>
#include <vector>

namespace iastudio {

/// One equality row: sum(coefficient * x[variable]) = rhs.
struct SparseRow {
  int id = 0;  ///< the caller's name for the row, reported back in Reduction
  std::vector<std::pair<int, long>> terms;  ///< (variable, coefficient), variables ascending
  long rhs = 0;
  std::string text;  ///< readable form, for the conflict text
};

struct Reduction {
  int equalityRows = 0;          ///< rows considered
  std::vector<int> independent;  ///< ids of the rows kept: a minimal spanning subset, in order
  std::vector<int> redundant;    ///< ids of the rows implied by earlier ones
  /// When inconsistent: the ids of the rows whose combination reads 0 = k (k != 0), and k.
  std::vector<int> conflict;
  long conflictValue = 0;
  std::string conflictText;  ///< the conflicting rows' readable forms, one per line

  [[nodiscard]] bool consistent() const { return conflict.empty(); }
};

/// Reduces the rows in their order (earlier rows are preferred as pivots, so surface rows given
/// first stay before volume rows) and stops at the first inconsistent combination. Each kept row
/// pivots on a variable chosen for sparsity (a unit coefficient, then the fewest rows): that
/// decides the cost only, never which rows are kept or what a conflict combines.
/// @throws Error when coefficients outgrow 64 bits (never seen on real models).
[[nodiscard]] Reduction reduceEqualities(const std::vector<SparseRow>& rows);

}  // namespace iastudio
