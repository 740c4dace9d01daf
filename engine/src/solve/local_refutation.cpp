#include "solve/local_refutation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>

#include "solve/equality_elimination.h"
#include "solve/feasibility_dive.h"

namespace iastudio {

namespace {
// Neighbourhood sizes in variables, each grown from the last.
constexpr size_t kSizes[] = {32, 128, 512};
// Seeds beyond this many are no neighbourhood.
constexpr size_t kMostSeeds = 64;
// A neighbourhood's dive: nodes per variable, plus these.
constexpr long kNodesPerVariable = 8;
constexpr long kNodes = 200;
}  // namespace

LocalRefutation::LocalRefutation(const SearchProblem& problem)
    : p_(problem), local_(problem.vars.size(), -1), rowSeen_(problem.rows.size(), 0) {
  const size_t n = p_.vars.size();
  rowsStart_.assign(n + 1, 0);
  for (const SearchRow& r : p_.rows)
    for (const auto& [v, a] : r.terms) ++rowsStart_[static_cast<size_t>(v) + 1];
  for (size_t k = 0; k < n; ++k) rowsStart_[k + 1] += rowsStart_[k];
  rows_.resize(rowsStart_[n]);
  std::vector<size_t> fill(rowsStart_.begin(), rowsStart_.end() - 1);
  for (size_t r = 0; r < p_.rows.size(); ++r)
    for (const auto& [v, a] : p_.rows[r].terms)
      rows_[fill[static_cast<size_t>(v)]++] = static_cast<int>(r);
}

bool LocalRefutation::refuted(const std::vector<std::pair<long, long>>& box,
                              const std::vector<int>& seeds, const SearchLimits& limits) {
  if (seeds.empty() || seeds.size() > kMostSeeds) return false;
  std::vector<int> members;  // the neighbourhood, in the order reached
  std::vector<int> seenRows;
  std::deque<int> queue;
  auto add = [&](int v) {
    if (local_[static_cast<size_t>(v)] >= 0) return;
    local_[static_cast<size_t>(v)] = static_cast<int>(members.size());
    members.push_back(v);
    queue.push_back(v);
  };
  for (int v : seeds) add(v);
  bool proved = false;
  for (const size_t size : kSizes) {
    if (limits.stop()) break;
    // Breadth-first over whole rows (each row reached brings all its variables) to the size.
    while (!queue.empty() && members.size() < size) {
      const int v = queue.front();
      queue.pop_front();
      for (size_t i = rowsStart_[static_cast<size_t>(v)];
           i < rowsStart_[static_cast<size_t>(v) + 1]; ++i) {
        const int r = rows_[i];
        if (rowSeen_[static_cast<size_t>(r)]) continue;
        rowSeen_[static_cast<size_t>(r)] = 1, seenRows.push_back(r);
        for (const auto& [w, a] : p_.rows[static_cast<size_t>(r)].terms) add(w);
      }
    }
    // The neighbourhood's problem: its variables in the box, every row wholly inside it.
    SearchProblem piece;
    for (int v : members) {
      SearchVariable var = p_.vars[static_cast<size_t>(v)];
      var.lo = box[static_cast<size_t>(v)].first, var.hi = box[static_cast<size_t>(v)].second;
      piece.vars.push_back(std::move(var));
    }
    std::vector<int> near;  // the rows of its variables
    for (int v : members)
      near.insert(near.end(), rows_.begin() + static_cast<long>(rowsStart_[static_cast<size_t>(v)]),
                  rows_.begin() + static_cast<long>(rowsStart_[static_cast<size_t>(v) + 1]));
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    for (const int r : near) {
      const SearchRow& row = p_.rows[static_cast<size_t>(r)];
      bool inside = true;
      for (const auto& [w, a] : row.terms) inside = inside && local_[static_cast<size_t>(w)] >= 0;
      if (!inside) continue;
      SearchRow copy = row;
      for (auto& [w, a] : copy.terms) w = local_[static_cast<size_t>(w)];
      piece.rows.push_back(std::move(copy));
    }
    const Eliminated reduced = eliminateEqualities(piece);
    SearchLimits dive = limits;
    dive.nodes = kNodes + kNodesPerVariable * static_cast<long>(members.size());
    const SearchResult r = reduced.infeasible ? SearchResult{SearchStatus::Infeasible, {}, false, 0}
                                              : feasibilityDive(reduced, INFINITY, dive);
    if (r.status == SearchStatus::Infeasible) {
      proved = true;
      break;
    }
    // A point of the neighbourhood proves nothing, and neither does a stopped dive; the whole
    // part reached: nothing larger to try.
    if (r.status == SearchStatus::Stopped || members.size() == p_.vars.size()) break;
  }
  for (int v : members) local_[static_cast<size_t>(v)] = -1;
  for (int r : seenRows) rowSeen_[static_cast<size_t>(r)] = 0;
  return proved;
}

}  // namespace iastudio
