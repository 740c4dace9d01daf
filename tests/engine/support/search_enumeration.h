#pragma once
// Every point of a small search problem enumerated, and the random rows the search suites draw:
// what the exact searches (level method, counted levels) are checked against.

#include <functional>
#include <optional>
#include <vector>

#include "iastudio/ratio.h"
#include "solve/lexicographic_search.h"
#include "solve/search_problem.h"

namespace iastudio::test {

struct Enumerated {
  std::vector<double> best;  ///< the lexicographically smallest ratio vector
  std::vector<long> worst;   ///< a point with the largest one
};

/// Every point in the (finite) domains; nullopt when none keeps the rows.
inline std::optional<Enumerated> enumerate(const SearchProblem& p) {
  std::vector<long> x(p.vars.size());
  std::optional<Enumerated> best;
  std::vector<double> worst;
  std::function<void(size_t)> walk = [&](size_t j) {
    if (j == x.size()) {
      if (!satisfies(p, x)) return;
      const std::vector<double> f = problemRatios(p, x);
      if (!best) best = Enumerated{f, x}, worst = f;
      if (compareRatioVectors(f, best->best) < 0) best->best = f;
      if (compareRatioVectors(f, worst) > 0) best->worst = x, worst = f;
      return;
    }
    for (long v = p.vars[j].lo; v <= p.vars[j].hi; ++v) x[j] = v, walk(j + 1);
  };
  walk(0);
  return best;
}

/// A row over up to 5 of the n variables, coefficients 1 to `largest` of either sign, of a
/// random kind (=, <=, >=, even) with its right-hand side in [rhsLo, rhsHi]; nullopt when fewer
/// than two variables were drawn. `uniform(a, b)` draws an integer in [a, b].
inline std::optional<SearchRow> randomSearchRow(const std::function<int(int, int)>& uniform, int n,
                                                int largest, int rhsLo, int rhsHi) {
  SearchRow row;
  for (int j = 0; j < n; ++j)
    if (uniform(0, 1) && static_cast<int>(row.terms.size()) < 5)
      row.terms.push_back({j, uniform(1, largest) * (uniform(0, 1) ? 1 : -1)});
  if (row.terms.size() < 2) return std::nullopt;
  const long rhs = uniform(rhsLo, rhsHi);
  switch (uniform(0, 3)) {
    case 0:
      row.lo = row.hi = rhs;
      break;
    case 1:
      row.hi = rhs;
      break;
    case 2:
      row.lo = rhs;
      break;
    default:
      row.lo = rhs, row.even = true, row.residue = static_cast<int>(rhs & 1);
      break;
  }
  return row;
}

}  // namespace iastudio::test
