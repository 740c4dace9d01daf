#pragma once
// Private: the ratio vector's entries as the level searches (level_search.h, counted_levels.h)
// see them, one per goal member of each variable, and the caps they put on them.

#include <cmath>
#include <vector>

#include "solve/search_problem.h"

namespace iastudio {

struct RatioEntry {
  int var;
  SearchVariable alone;  ///< the variable's domain-free copy with this one goal member
};

/// Every goal member of every variable, in variable order.
[[nodiscard]] inline std::vector<RatioEntry> ratioEntries(const SearchProblem& p) {
  std::vector<RatioEntry> entries;
  for (size_t k = 0; k < p.vars.size(); ++k)
    for (const GoalMember& m : p.vars[k].goals) {
      RatioEntry e{static_cast<int>(k), {}};
      e.alone.goals = {m};
      entries.push_back(std::move(e));
    }
  return entries;
}

// "Below t" as a cap: ratios within compareRatios' tolerance of t count as t.
constexpr double kBelowLevel = 1 - 2e-9;
// Below an infinite ratio (a goal's curve at x <= 0): any finite one.
constexpr double kFiniteLevel = 1e12;
// Bisect while the point's level is this far above the proved floor; closer, step below it.
constexpr double kBisectAbove = 1.02;

/// The cap "below t".
[[nodiscard]] inline double belowLevel(double t) {
  return std::isinf(t) ? kFiniteLevel : t * kBelowLevel;
}

}  // namespace iastudio
