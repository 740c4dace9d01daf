// Goals from sizes, as Cubit derives them (curve_goals.h).

#include "iastudio/curve_goals.h"

#include <algorithm>
#include <sstream>

#include "iastudio/error.h"

namespace iastudio {

ById<CurveGoal> curveGoals(const Model& model, const Settings& settings) {
  const double fallback = settings.size.value_or(defaultSize(model));
  ById<CurveGoal> goals;
  for (const Curve& c : model.curves()) {
    CurveGoal g;
    g.curve = c.id;
    const CurveSettings* cs = nullptr;
    if (auto it = settings.curves.find(c.id); it != settings.curves.end()) cs = &it->second;
    // 0 means "not set yet" (every valid size is positive).
    double size = cs && cs->size ? *cs->size : 0.0;
    auto takeSmallest = [&size](const std::optional<double>& candidate) {
      if (candidate && (size == 0 || *candidate < size)) size = *candidate;
    };
    if (size == 0)
      for (Id s : c.surfaces)
        if (auto it = settings.surfaces.find(s); it != settings.surfaces.end())
          takeSmallest(it->second.size);
    if (size == 0)
      for (Id s : c.surfaces)
        for (Id v : model.surface(s).volumes)  // a merged curve: the smallest of its volumes'
          if (auto it = settings.volumes.find(v); it != settings.volumes.end())
            takeSmallest(it->second.size);
    g.size = size > 0 ? size : fallback;
    g.goal = std::max(1.0, c.length / g.size);
    if (cs && cs->intervals) {
      g.goal = *cs->intervals;
      g.size = 0;
      g.firmness = cs->firmness.value_or(Firmness::Soft);
    } else if (cs && cs->firmness) {
      g.firmness = *cs->firmness;
    }
    // A closed curve of 1 or 2 intervals has no sound mesh: one edge from a node to itself, or
    // two edges on the same chord. Unless the user says otherwise, it gets at least
    // closedCurveMinimum (3, as meshers expect), and a goal no lower, so the minimum costs no
    // ratio.
    if (c.closed && !(cs && (cs->lo || cs->intervals))) {
      const long minimum = settings.closedCurveMinimum.value_or(kClosedCurveMinimum);
      g.lo = std::max(g.lo, minimum);
      g.goal = std::max(g.goal, static_cast<double>(minimum));
    }
    if (!(g.goal <= kLargestGoal)) {
      std::ostringstream s;
      s << displayName(EntityKind::Curve, c.id) << ": a goal of " << g.goal << " intervals";
      if (g.size > 0) s << " (length " << c.length << " / size " << g.size << ")";
      s << " is beyond the largest supported, 2^40";
      throw InputError(s.str());
    }
    if (cs && cs->lo) g.lo = *cs->lo;
    if (cs && cs->hi) g.hi = *cs->hi;
    if (g.firmness == Firmness::Hard) {
      g.lo = static_cast<long>(g.goal);
      g.hi = g.lo;
    }
    goals.push_back(g);
  }
  return goals;
}

}  // namespace iastudio
