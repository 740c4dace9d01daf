#include "sweep/surface_groups.h"

#include <algorithm>
#include <map>

#include "common/union_find.h"

namespace iastudio {

std::vector<std::vector<Id>> surfacesConnectedByCurves(const Model& m,
                                                       const std::set<Id>& members) {
  const std::vector<Id> ids(members.begin(), members.end());
  std::map<Id, size_t> index;
  for (size_t i = 0; i < ids.size(); ++i) index[ids[i]] = i;
  UnionFind uf(ids.size());
  for (Id s : ids)
    for (Id loopId : m.surface(s).loops)
      for (const CurveUse& u : m.loop(loopId).uses)
        for (Id other : m.curve(u.curve).surfaces)
          if (other != s && index.count(other)) uf.join(index[s], index[other]);
  std::map<size_t, std::vector<Id>> groups;
  for (Id s : ids) groups[uf.find(index[s])].push_back(s);
  std::vector<std::vector<Id>> ordered;
  for (auto& [root, surfaces] : groups) ordered.push_back(surfaces);
  std::sort(ordered.begin(), ordered.end());
  return ordered;
}

}  // namespace iastudio
