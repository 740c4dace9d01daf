#include "sweep/path_rows.h"

#include <algorithm>
#include <map>

#include "sweep/sweep_rows.h"

namespace iastudio {

namespace {

LinearForm weightOf(const SweepPath& p, int sign) {
  LinearForm f;
  for (const PathStep& s : p.steps)
    if (s.weight != 0) f[s.curve] += sign * s.weight;
  return f;
}

std::string setLabel(const std::vector<LinkingSet>& sets, int set) {
  return set ? linkingSetKindName(sets[static_cast<size_t>(set - 1)].kind) : "path";
}

}  // namespace

std::vector<ConstraintRow> chainedPathRows(const std::vector<SweepPath>& paths,
                                           const std::vector<LinkingSet>& sets, Id volume) {
  std::map<std::pair<int, int>, std::vector<std::pair<const SweepPath*, int>>> byPair;
  for (const SweepPath& p : paths) {
    const int a = std::min(p.fromSuperVertex, p.toSuperVertex);
    const int b = std::max(p.fromSuperVertex, p.toSuperVertex);
    byPair[{a, b}].push_back({&p, p.fromSuperVertex == a ? 1 : -1});
  }
  std::vector<ConstraintRow> rows;
  for (const auto& [pair, chain] : byPair) {
    for (size_t i = 1; i < chain.size(); ++i) {
      LinearForm f = weightOf(*chain[i].first, chain[i].second);
      for (const auto& [c, v] : weightOf(*chain[i - 1].first, chain[i - 1].second)) f[c] -= v;
      const int setA = chain[i].first->linkingSet, setB = chain[i - 1].first->linkingSet;
      rows.push_back(volumeRow(f, Sense::Equal, 0, RowKind::SweepPath, volume,
                               setLabel(sets, setA) + ", linking set " + std::to_string(setA) +
                                   " vs " + std::to_string(setB)));
    }
  }
  return rows;
}

}  // namespace iastudio
