#pragma once
// Private: a row's terms as a vector of (variable, coefficient) sorted by variable, the form in
// which presolve and the equality elimination edit rows (a map per row was most of their time).

#include <algorithm>
#include <utility>
#include <vector>

namespace iastudio {

using Terms = std::vector<std::pair<int, long>>;

/// The terms sorted by variable, each variable's coefficients summed, zeros dropped. In place:
/// presolve makes one a row, and on 155,000 rows the allocations were a tenth of its set-up.
[[nodiscard]] inline Terms sortedTerms(Terms terms) {
  const auto byVariable = [](const auto& a, const auto& b) { return a.first < b.first; };
  if (!std::is_sorted(terms.begin(), terms.end(), byVariable))
    std::sort(terms.begin(), terms.end(), byVariable);
  size_t kept = 0;
  for (size_t i = 0; i < terms.size(); ++i) {
    if (kept > 0 && terms[kept - 1].first == terms[i].first)
      terms[kept - 1].second += terms[i].second;
    else
      terms[kept++] = terms[i];
    if (terms[kept - 1].second == 0) --kept;
  }
  terms.resize(kept);
  return terms;
}

/// The first term of sorted terms whose variable is k or later.
template <class Iterator>
[[nodiscard]] Iterator lowerTerm(Iterator begin, Iterator end, int k) {
  return std::lower_bound(begin, end, k,
                          [](const std::pair<int, long>& t, int v) { return t.first < v; });
}

/// Variable k's term in sorted terms, or end.
template <class Iterator>
[[nodiscard]] Iterator findTerm(Iterator begin, Iterator end, int k) {
  const Iterator it = lowerTerm(begin, end, k);
  return it != end && it->first == k ? it : end;
}

/// Variable k's coefficient in sorted terms (0 when it has none).
[[nodiscard]] inline long coefficientOf(const Terms& terms, int k) {
  const auto it = findTerm(terms.begin(), terms.end(), k);
  return it != terms.end() ? it->second : 0;
}

}  // namespace iastudio
