#include "solve/local_box_search.h"

#include <algorithm>
#include <cmath>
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

SearchLimits diveLimits(const SearchLimits& limits, size_t variables) {
  SearchLimits dive = limits;
  dive.nodes = kNodes + kNodesPerVariable * static_cast<long>(variables);
  return dive;
}
}  // namespace

LocalBoxSearch::LocalBoxSearch(const SearchProblem& problem)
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

template <typename Visit>
void LocalBoxSearch::grow(const std::vector<int>& seeds, const SearchLimits& limits, Visit visit) {
  if (seeds.empty() || seeds.size() > kMostSeeds) return;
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
  size_t tried = 0;  // members at the last visit
  for (const size_t size : kSizes) {
    if (limits.stop()) break;
    // Each row reached brings all its variables.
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
    // No larger than the last (the seeds' rows reach no further): nothing new to try.
    if (members.size() == tried) break;
    tried = members.size();
    if (visit(members) || members.size() == p_.vars.size()) break;  // or the whole part
  }
  for (int v : members) local_[static_cast<size_t>(v)] = -1;
  for (int r : seenRows) rowSeen_[static_cast<size_t>(r)] = 0;
}

std::vector<SearchVariable> LocalBoxSearch::variablesInBox(
    const std::vector<int>& members, const std::vector<std::pair<long, long>>& box) const {
  std::vector<SearchVariable> vars;
  for (int v : members) {
    SearchVariable var = p_.vars[static_cast<size_t>(v)];
    var.lo = box[static_cast<size_t>(v)].first, var.hi = box[static_cast<size_t>(v)].second;
    vars.push_back(std::move(var));
  }
  return vars;
}

std::vector<int> LocalBoxSearch::rowsNear(const std::vector<int>& members) const {
  std::vector<int> near;
  for (int v : members)
    near.insert(near.end(), rows_.begin() + static_cast<long>(rowsStart_[static_cast<size_t>(v)]),
                rows_.begin() + static_cast<long>(rowsStart_[static_cast<size_t>(v) + 1]));
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  return near;
}

bool LocalBoxSearch::refuted(const std::vector<std::pair<long, long>>& box,
                             const std::vector<int>& seeds, const SearchLimits& limits) {
  bool proved = false;
  grow(seeds, limits, [&](const std::vector<int>& members) {
    // Its variables in the box, every row wholly inside it.
    SearchProblem piece;
    piece.vars = variablesInBox(members, box);
    for (const int r : rowsNear(members)) {
      const SearchRow& row = p_.rows[static_cast<size_t>(r)];
      bool inside = true;
      for (const auto& [w, a] : row.terms) inside = inside && local_[static_cast<size_t>(w)] >= 0;
      if (!inside) continue;
      SearchRow copy = row;
      for (auto& [w, a] : copy.terms) w = local_[static_cast<size_t>(w)];
      piece.rows.push_back(std::move(copy));
    }
    const Eliminated reduced = eliminateEqualities(piece);
    const SearchResult r =
        reduced.infeasible ? SearchResult{SearchStatus::Infeasible, {}, false, 0}
                           : feasibilityDive(reduced, INFINITY, diveLimits(limits, members.size()));
    proved = r.status == SearchStatus::Infeasible;
    // A point of the neighbourhood proves nothing; a stopped dive, nothing larger either.
    return proved || r.status == SearchStatus::Stopped;
  });
  return proved;
}

std::optional<std::vector<long>> LocalBoxSearch::pointNear(
    const std::vector<std::pair<long, long>>& box, const std::vector<int>& seeds,
    const std::vector<long>& x, const SearchLimits& limits) {
  std::optional<std::vector<long>> found;
  grow(seeds, limits, [&](const std::vector<int>& members) {
    // Its variables in the box, every row it touches with the others held at x.
    SearchProblem piece;
    piece.vars = variablesInBox(members, box);
    std::vector<long> hints;
    for (size_t i = 0; i < members.size(); ++i)
      hints.push_back(
          std::clamp(x[static_cast<size_t>(members[i])], piece.vars[i].lo, piece.vars[i].hi));
    for (const int r : rowsNear(members)) {
      const SearchRow& row = p_.rows[static_cast<size_t>(r)];
      SearchRow copy;
      copy.even = row.even;
      __int128 held = 0;
      for (const auto& [w, a] : row.terms) {
        const int k = local_[static_cast<size_t>(w)];
        if (k >= 0)
          copy.terms.push_back({k, a});
        else
          held += static_cast<__int128>(a) * x[static_cast<size_t>(w)];
      }
      // Shifted bounds stay inside the open ones (a finite bound never becomes open).
      const __int128 inside = kOpenRow - 1;
      copy.lo = row.lo <= -kOpenRow
                    ? row.lo
                    : static_cast<long>(std::clamp<__int128>(row.lo - held, -inside, inside));
      copy.hi = row.hi >= kOpenRow
                    ? row.hi
                    : static_cast<long>(std::clamp<__int128>(row.hi - held, -inside, inside));
      copy.residue = static_cast<int>(((row.residue - held) % 2 + 2) % 2);
      piece.rows.push_back(std::move(copy));
    }
    const Eliminated reduced = eliminateEqualities(piece);
    if (reduced.infeasible) return false;
    const std::vector<long> extended = extendPoint(piece, hints);
    const SearchResult r =
        feasibilityDive(reduced, INFINITY, diveLimits(limits, members.size()), &extended);
    if (r.best) {
      std::vector<long> point = x;
      for (size_t i = 0; i < members.size(); ++i)
        point[static_cast<size_t>(members[i])] = (*r.best)[i];
      bool inBox = satisfies(p_, point);
      for (size_t k = 0; k < point.size() && inBox; ++k)
        inBox = box[k].first <= point[k] && point[k] <= box[k].second;
      if (inBox) found = std::move(point);
    }

    return found.has_value() || r.status == SearchStatus::Stopped;
  });
  return found;
}

}  // namespace iastudio
