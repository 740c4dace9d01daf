#pragma once
// Rows compared as sets in a canonical form (terms sorted, equalities signed so the first
// coefficient is positive), so tests can state a surface's rows as the geometry gives them.

#include <algorithm>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "iastudio/constraint_system.h"

namespace iastudio::test {

/// A row in canonical form: terms sorted, equality rows signed so the first coefficient is > 0.
struct Row {
  std::vector<std::pair<Id, long>> terms;
  Sense sense;
  long rhs;
  bool operator<(const Row& o) const {
    return std::tie(terms, sense, rhs) < std::tie(o.terms, o.sense, o.rhs);
  }
  bool operator==(const Row& o) const { return !(*this < o) && !(o < *this); }
};

inline Row canonical(std::vector<std::pair<Id, long>> terms, Sense sense, long rhs) {
  std::sort(terms.begin(), terms.end());
  if (sense == Sense::Equal && !terms.empty() && terms.front().second < 0) {
    for (auto& t : terms) t.second = -t.second;
    rhs = -rhs;
  }
  return {terms, sense, rhs};
}

inline Row eq(std::vector<std::pair<Id, long>> terms) {
  return canonical(std::move(terms), Sense::Equal, 0);
}
/// a + b + ... = c + d + ...
inline Row sums(std::vector<Id> left, std::vector<Id> right) {
  std::vector<std::pair<Id, long>> terms;
  for (Id c : left) terms.push_back({c, 1});
  for (Id c : right) terms.push_back({c, -1});
  return eq(terms);
}
/// The sum of the curves is even and at least rhs + 4 (an Even row, sense.h).
inline Row even(std::vector<Id> curves, long rhs = 0) {
  std::vector<std::pair<Id, long>> terms;
  for (Id c : curves) terms.push_back({c, 1});
  return canonical(terms, Sense::Even, rhs);
}
inline Row atLeast(std::vector<Id> curves, long m) {
  std::vector<std::pair<Id, long>> terms;
  for (Id c : curves) terms.push_back({c, 1});
  return canonical(terms, Sense::GreaterEqual, m);
}

inline std::multiset<Row> rowsOf(const ConstraintSystem& system, Id surface) {
  std::multiset<Row> rows;
  for (const ConstraintRow& r : system.rows) {
    if (r.origin.entityKind != EntityKind::Surface || r.origin.entity != surface) continue;
    std::vector<std::pair<Id, long>> terms;
    for (const Term& t : r.terms) terms.push_back({t.curve, t.coefficient});
    rows.insert(canonical(terms, r.sense, r.rhs));
  }
  return rows;
}

inline ConstraintSystem build(const Model& model, const Settings& settings = {}) {
  return buildConstraintSystem(model, settings);
}

}  // namespace iastudio::test
