#include "solve/row_components.h"

#include <algorithm>

#include "common/union_find.h"

namespace iastudio {

std::vector<RowComponent> rowComponents(const SearchProblem& p) {
  UnionFind byRows(p.vars.size());
  for (const SearchRow& r : p.rows)
    for (size_t t = 1; t < r.terms.size(); ++t)
      byRows.join(static_cast<size_t>(r.terms[0].first), static_cast<size_t>(r.terms[t].first));
  std::vector<RowComponent> out;
  std::vector<int> componentOfRoot(p.vars.size(), -1), local(p.vars.size(), -1);
  for (size_t k = 0; k < p.vars.size(); ++k) {
    int& c = componentOfRoot[byRows.find(k)];
    if (c < 0) c = static_cast<int>(out.size()), out.emplace_back();
    local[k] = static_cast<int>(out[static_cast<size_t>(c)].vars.size());
    out[static_cast<size_t>(c)].vars.push_back(static_cast<int>(k));
    out[static_cast<size_t>(c)].problem.vars.push_back(p.vars[k]);
  }
  for (size_t i = 0; i < p.rows.size(); ++i) {
    const SearchRow& r = p.rows[i];
    if (r.terms.empty()) continue;
    SearchRow row = r;
    for (auto& [k, a] : row.terms) k = local[static_cast<size_t>(k)];
    RowComponent& c = out[static_cast<size_t>(
        componentOfRoot[byRows.find(static_cast<size_t>(r.terms.front().first))])];
    c.rows.push_back(static_cast<int>(i));
    c.problem.rows.push_back(std::move(row));
  }
  return out;
}

bool mayBreak(const SearchProblem& p, const SearchRow& r) {
  if (r.even) return true;
  // The least and greatest sums over the domains; an open side only matters where the row has
  // a bound on that side.
  __int128 least = 0, most = 0;
  bool leastOpen = false, mostOpen = false;
  for (const auto& [k, a] : r.terms) {
    const SearchVariable& v = p.vars[static_cast<size_t>(k)];
    const long low = a > 0 ? v.lo : v.hi, high = a > 0 ? v.hi : v.lo;  // of a * x, in order
    if (isUnbounded(low))
      leastOpen = true;
    else
      least += static_cast<__int128>(a) * low;
    if (isUnbounded(high))
      mostOpen = true;
    else
      most += static_cast<__int128>(a) * high;
  }
  return (r.lo > -kOpenRow && (leastOpen || least < r.lo)) ||
         (r.hi < kOpenRow && (mostOpen || most > r.hi));
}

SearchProblem withoutUnbreakableRows(const SearchProblem& p) {
  SearchProblem out;
  out.vars = p.vars;
  for (const SearchRow& r : p.rows)
    if (mayBreak(p, r)) out.rows.push_back(r);
  return out;
}

}  // namespace iastudio
