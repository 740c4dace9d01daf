#include "solve/refutation.h"

#include <numeric>

#include "iastudio/error.h"
#include "iastudio/reduction.h"

namespace iastudio {

namespace {
// Elimination is quadratic in the rows; large components go straight to the general method.
constexpr size_t kEliminationRows = 100;
}  // namespace

std::optional<Conflict> singleRowConflict(const Problem& p, const std::vector<int>& rows) {
  for (int r : rows) {
    const ProblemRow& row = p.rows[static_cast<size_t>(r)];
    if (row.sense == Sense::LessEqual || row.sense == Sense::GreaterEqual) continue;
    long g = row.sense == Sense::Even ? 2 : 0;
    for (const auto& term : row.terms) g = std::gcd(g, term.second);
    if (g != 0 && row.rhs % g != 0) return Conflict{{r}, {}};
    if (row.sense != Sense::Equal || row.terms.size() != 1) continue;
    const auto [j, a] = row.terms[0];
    const ProblemVariable& v = p.variables[static_cast<size_t>(j)];
    const long value = row.rhs / a;  // exact: a divides rhs here
    if ((v.lo && value < *v.lo) || (v.hi && value > *v.hi)) return Conflict{{r}, {j}};
  }
  return std::nullopt;
}

std::optional<Conflict> equalityConflict(const Problem& p, const std::vector<int>& vars,
                                         const std::vector<int>& rows) {
  if (auto single = singleRowConflict(p, rows)) return single;
  if (rows.size() > kEliminationRows) return std::nullopt;
  // Row r keeps id r; a fixed variable j gets id (number of rows) + j.
  std::vector<SparseRow> equalities;
  for (int r : rows) {
    const ProblemRow& row = p.rows[static_cast<size_t>(r)];
    if (row.sense == Sense::Equal) equalities.push_back({r, row.terms, row.rhs, row.name});
  }
  if (equalities.empty()) return std::nullopt;
  const int firstFixedId = static_cast<int>(p.rows.size());
  for (int j : vars) {
    const ProblemVariable& v = p.variables[static_cast<size_t>(j)];
    if (v.lo && v.hi && *v.lo == *v.hi)
      equalities.push_back({firstFixedId + j, {{j, 1}}, *v.lo, v.name});
  }
  Reduction reduction;
  try {
    reduction = reduceEqualities(equalities);
  } catch (const Error&) {
    return std::nullopt;  // coefficients beyond 64 bits: the general method decides
  }
  if (reduction.consistent()) return std::nullopt;
  Conflict conflict;
  for (int id : reduction.conflict)
    id < firstFixedId ? conflict.rows.push_back(id)
                      : conflict.variables.push_back(id - firstFixedId);
  return conflict;
}

}  // namespace iastudio
