#pragma once
// Private: the solver's working form of a problem after presolve (presolve.h). Each variable
// stands for one or more of the problem's columns (an equality class, x_column = scale * X +
// offset), so it may carry several goals; each row is a range with an optional parity:
//   lo <= sum(coefficient * X) <= hi, and with `even` also sum = residue (mod 2).
// An ia-problem "=" row is lo = hi, "<=" and ">=" one open side, "even" [rhs + 4, inf) with
// residue rhs mod 2; a Cubit parity slack "sum - 2e = 0, e >= 2" becomes [4, inf), even.

#include <limits>
#include <optional>
#include <utility>
#include <vector>

namespace iastudio {

/// A domain bound this large means "no bound": no answer takes a value near it, and sums of
/// bounded coefficients times it stay far inside 128 bits.
constexpr long kNoBound = 1L << 50;
/// A row bound this large means "open" on that side.
constexpr long kOpenRow = std::numeric_limits<long>::max() / 2;

/// Whether a domain bound means "no bound".
[[nodiscard]] inline bool isUnbounded(long bound) {
  return bound <= -kNoBound || bound >= kNoBound;
}
/// floor(a / b) and ceil(a / b) for b != 0, on 128 bits.
[[nodiscard]] inline __int128 floorDiv(__int128 a, __int128 b) {
  const __int128 q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}
[[nodiscard]] inline __int128 ceilDiv(__int128 a, __int128 b) { return -floorDiv(-a, b); }
/// A 128-bit value as a domain bound, "no bound" beyond kNoBound.
[[nodiscard]] inline long clampToBound(__int128 v) {
  if (v <= -kNoBound) return -kNoBound;
  if (v >= kNoBound) return kNoBound;
  return static_cast<long>(v);
}

/// A domain bound as a real number, +-`infinity` where it means "no bound".
[[nodiscard]] inline double realDomainBound(long bound, double infinity) {
  if (bound <= -kNoBound) return -infinity;
  if (bound >= kNoBound) return infinity;
  return static_cast<double>(bound);
}
/// A row bound as a real number, +-`infinity` where the row is open.
[[nodiscard]] inline double realRowBound(long bound, double infinity) {
  if (bound <= -kOpenRow) return -infinity;
  if (bound >= kOpenRow) return infinity;
  return static_cast<double>(bound);
}

/// One goal of a variable: the ratio of `goal` at the column value scale * X + offset.
struct GoalMember {
  double goal = 1;
  int scale = 1;  ///< +1 or -1
  long offset = 0;
};

struct SearchVariable {
  long lo = -kNoBound, hi = kNoBound;
  int parity = -1;  ///< -1 any, 0 even, 1 odd
  std::vector<GoalMember> goals;
};

struct SearchRow {
  std::vector<std::pair<int, long>> terms;  ///< (variable, coefficient), coefficient != 0
  long lo = -kOpenRow, hi = kOpenRow;
  bool even = false;  ///< sum = residue (mod 2) as well
  int residue = 0;
};

struct SearchProblem {
  std::vector<SearchVariable> vars;
  std::vector<SearchRow> rows;
};

/// Whether x (one value per variable) keeps every row and domain.
[[nodiscard]] bool satisfies(const SearchProblem& problem, const std::vector<long>& x);

}  // namespace iastudio
