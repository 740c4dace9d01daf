#include "solve/infeasibility.h"

#include <algorithm>
#include <map>

#include "common/deletion_filter.h"
#include "common/union_find.h"
#include "solve/feasibility_dive.h"
#include "solve/lexicographic_search.h"
#include "solve/lp_feasibility.h"
#include "solve/presolve.h"

namespace iastudio {

namespace {
constexpr long kOracleNodes = 20'000;
}

bool provedInfeasible(const Problem& p, const std::vector<int>& rows,
                      const std::vector<char>& relaxed, const SearchLimits& limits) {
  // The sub-problem over the columns these rows use.
  std::map<int, int> local;
  Problem sub;
  for (int r : rows)
    for (const auto& [j, a] : p.rows[static_cast<size_t>(r)].terms)
      if (!local.count(j)) {
        local[j] = static_cast<int>(sub.variables.size());
        ProblemVariable v = p.variables[static_cast<size_t>(j)];
        if (!relaxed.empty() && relaxed[static_cast<size_t>(j)]) v.lo.reset(), v.hi.reset();
        v.goal.reset();  // feasibility only
        sub.variables.push_back(v);
      }
  for (int r : rows) {
    ProblemRow row = p.rows[static_cast<size_t>(r)];
    for (auto& term : row.terms) term.first = local.at(term.first);
    sub.rows.push_back(std::move(row));
  }
  const Presolved pre = presolve(sub);
  if (pre.infeasible) return true;
  const SearchProblem& sp = pre.problem;
  UnionFind parts(sp.vars.size());
  for (const SearchRow& r : sp.rows)
    for (size_t t = 1; t < r.terms.size(); ++t)
      parts.join(static_cast<size_t>(r.terms[0].first), static_cast<size_t>(r.terms[t].first));
  std::map<size_t, std::vector<int>> rowsByPart;
  for (size_t r = 0; r < sp.rows.size(); ++r)
    rowsByPart[parts.find(static_cast<size_t>(sp.rows[r].terms.front().first))].push_back(
        static_cast<int>(r));
  for (const auto& [root, partRows] : rowsByPart) {
    SearchProblem part;
    std::map<int, int> index;
    for (int r : partRows) {
      SearchRow row = sp.rows[static_cast<size_t>(r)];
      for (auto& [k, a] : row.terms) {
        if (!index.count(k)) {
          index[k] = static_cast<int>(part.vars.size());
          part.vars.push_back(sp.vars[static_cast<size_t>(k)]);
        }
        k = index.at(k);
      }
      part.rows.push_back(std::move(row));
    }
    SearchLimits oracle = limits;
    oracle.nodes = kOracleNodes;
    if (lpRelaxation(part, oracle).infeasible) return true;
    const SearchResult r =
        part.vars.size() <= 60 ? lexicographicSearch(part, oracle) : feasibilityDive(part, oracle);
    if (r.status == SearchStatus::Infeasible) return true;
  }
  return false;
}

Conflict explainInfeasibility(const Problem& p, const std::vector<int>& columns,
                              const std::vector<int>& rows, const SearchLimits& limits) {
  if (auto quick = equalityConflict(p, columns, rows)) return *quick;
  Conflict conflict;
  const std::vector<char> none;
  const auto keepGoing = [&] { return !limits.stop(); };
  // Last rows first: the earliest (surface) rows, usually the plainest, are the ones kept.
  conflict.rows = deletionFilter<int>(
      rows,
      [&](const std::vector<int>& subset) { return provedInfeasible(p, subset, none, limits); },
      keepGoing);
  // Only columns of the kept rows can take part; their bounds are tested first to last.
  std::vector<int> used;
  for (int r : conflict.rows)
    for (const auto& [j, a] : p.rows[static_cast<size_t>(r)].terms) used.push_back(j);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  const std::vector<int> order(used.rbegin(), used.rend());
  const std::vector<int> needed = deletionFilter<int>(
      order,
      [&](const std::vector<int>& keep) {
        std::vector<char> relaxed(p.variables.size(), 0);
        for (int j : used) relaxed[static_cast<size_t>(j)] = 1;
        for (int j : keep) relaxed[static_cast<size_t>(j)] = 0;
        return provedInfeasible(p, conflict.rows, relaxed, limits);
      },
      keepGoing);
  conflict.variables.assign(needed.rbegin(), needed.rend());
  return conflict;
}

}  // namespace iastudio
