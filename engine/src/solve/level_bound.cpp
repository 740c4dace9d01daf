#include "solve/level_bound.h"

#include <algorithm>
#include <cmath>

#include "solve/domain_propagation.h"
#include "solve/goal_ratios.h"

namespace iastudio {

namespace {

/// Whether propagation proves that no point keeps every ratio at or under `cap`.
bool refuted(const SearchProblem& p, double cap) {
  Propagator prop(p);
  for (size_t k = 0; k < p.vars.size(); ++k) {
    if (p.vars[k].goals.empty()) continue;
    const auto [lo, hi] = valuesUnderCap(p.vars[k], cap);
    if (!prop.restrict(static_cast<int>(k), lo, hi)) return true;
  }
  prop.queueAll();
  return !prop.propagate();
}

}  // namespace

LevelBound provedLevelBound(const SearchProblem& p, double bestLargest,
                            const SearchLimits& limits) {
  LevelBound bound;
  // Each variable alone: its best ratio within its own domain.
  for (const SearchVariable& v : p.vars)
    if (!v.goals.empty())
      bound.value = std::max(bound.value, maxRatio(v, bestValue(v, v.lo, v.hi, v.parity)));
  if (!std::isfinite(bestLargest) || bestLargest <= bound.value * (1 + 1e-12)) {
    bound.firstLevelProved = std::isfinite(bestLargest) && bestLargest <= bound.value * (1 + 1e-12);
    if (bound.firstLevelProved) bound.value = bestLargest;
    return bound;
  }
  const double justBelow = bestLargest * (1 - 1e-9);
  if (refuted(p, justBelow)) {
    bound.value = bestLargest;
    bound.firstLevelProved = true;
    return bound;
  }
  double lo = bound.value, hi = justBelow;  // lo: a floor or a refuted cap; hi: not refuted
  for (int i = 0; i < 24 && hi / lo > 1 + 1e-6 && !limits.stop(); ++i) {
    const double mid = std::sqrt(lo * hi);
    if (refuted(p, mid)) {
      lo = mid;
      bound.value = std::max(bound.value, mid);
    } else {
      hi = mid;
    }
  }
  return bound;
}

}  // namespace iastudio
