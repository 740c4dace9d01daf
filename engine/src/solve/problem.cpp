// The independent check of an answer, and its ratio vector (problem.h).

#include "iastudio/problem.h"

#include "iastudio/error.h"

namespace iastudio {

bool rowHolds(const ProblemRow& row, const std::vector<long>& x) {
  __int128 s = 0;
  for (const auto& [c, a] : row.terms) s += static_cast<__int128>(a) * x[static_cast<size_t>(c)];
  return senseHolds(row.sense, s, row.rhs);
}

Violations checkSolution(const Problem& p, const std::vector<long>& x) {
  Violations v;
  if (x.size() != p.variables.size())
    throw InputError("solution has " + std::to_string(x.size()) + " values for " +
                     std::to_string(p.variables.size()) + " variables");
  for (size_t r = 0; r < p.rows.size(); ++r)
    if (!rowHolds(p.rows[r], x)) v.rows.push_back(static_cast<int>(r));
  for (size_t j = 0; j < p.variables.size(); ++j) {
    const ProblemVariable& var = p.variables[j];
    if ((var.lo && x[j] < *var.lo) || (var.hi && x[j] > *var.hi))
      v.variables.push_back(static_cast<int>(j));
  }
  return v;
}

std::vector<double> ratioVector(const Problem& p, const std::vector<long>& x) {
  std::vector<double> f;
  for (size_t j = 0; j < p.variables.size(); ++j)
    if (p.variables[j].goal) f.push_back(goalRatio(*p.variables[j].goal, x[j]));
  return sortedDecreasing(std::move(f));
}

}  // namespace iastudio
