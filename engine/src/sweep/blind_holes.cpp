#include "sweep/blind_holes.h"

#include <algorithm>
#include <set>

#include "sweep/projected_overlap.h"
#include "sweep/sweep_rows.h"

namespace iastudio {

namespace {

/// Whether `b >= 1` implies `a >= 1`: a - b has only non-negative terms and is not zero (every
/// interval is at least 1).
bool implies(const LinearForm& b, const LinearForm& a) {
  LinearForm d = a;
  for (const auto& [c, v] : b) d[c] -= v;
  bool equal = true;
  for (const auto& [c, v] : d) {
    if (v < 0) return false;
    equal = equal && v == 0;
  }
  return !equal;
}

}  // namespace

std::vector<ConstraintRow> layerOrderRows(const SweepContext& c, const SuperVertices& sv,
                                          const LinkingSets& sets, const LayerLevels& levels,
                                          std::vector<std::string>& notes) {
  std::set<int> blindEnds;  // super-vertices that close a blind hole
  for (const LinkingSet& set : sets.list)
    if (set.kind == LinkingSetKind::BlindHole)
      for (int id : set.superVertices) blindEnds.insert(id);
  const double scale = c.model.boundingBox().diagonal();
  auto along = [&](const SuperVertex& s) { return dot(s.position, c.direction); };
  auto levelOf = [&](int id) {
    const auto it = levels.ofNode.find(-id);
    return it == levels.ofNode.end() ? LinearForm{} : it->second;
  };
  auto componentOf = [&](int id) {
    const auto it = levels.componentOf.find(-id);
    return it == levels.componentOf.end() ? 0L : it->second;
  };
  struct Candidate {
    LinearForm form;
    std::string label;
  };
  std::vector<Candidate> candidates;
  for (const SuperVertex& s : sv.list) {
    if (!s.source) continue;
    for (const SuperVertex& t : sv.list) {
      if (t.source) continue;
      if (componentOf(s.id) != componentOf(t.id)) {
        notes.push_back("source group " + std::to_string(s.id) + " and target group " +
                        std::to_string(t.id) + " are not connected by linking surfaces");
        continue;
      }
      if (along(s) >= along(t) - 1e-6 * scale) continue;  // not before it along the sweep
      LinearForm f = levelOf(t.id);
      for (const auto& [curve, v] : levelOf(s.id)) f[curve] -= v;
      const auto terms = termsOf(f);
      const bool automatic = !terms.empty() && std::all_of(terms.begin(), terms.end(), [](auto& x) {
        return x.coefficient > 0;
      });
      if (automatic) continue;  // before the costlier overlap test
      if (projectedOverlapArea(c.model, s.surfaces, t.surfaces, c.direction) <=
          1e-6 * scale * scale)
        continue;
      const bool blind = blindEnds.count(s.id) || blindEnds.count(t.id);
      candidates.push_back({f, std::string(blind ? "blind hole" : "layer order") +
                                   ", source group " + std::to_string(s.id) +
                                   " above target group " + std::to_string(t.id)});
    }
  }
  std::vector<ConstraintRow> rows;
  for (size_t i = 0; i < candidates.size(); ++i) {
    bool implied = false;
    for (size_t j = 0; j < candidates.size() && !implied; ++j)
      implied = (i != j && implies(candidates[j].form, candidates[i].form)) ||
                (j < i && termsOf(candidates[j].form) == termsOf(candidates[i].form));
    if (!implied)
      rows.push_back(volumeRow(candidates[i].form, Sense::GreaterEqual, 1, RowKind::SweepOrder,
                               c.spec.volume, candidates[i].label));
  }
  return rows;
}

}  // namespace iastudio
