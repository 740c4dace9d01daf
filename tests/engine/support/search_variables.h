#pragma once
// The solver's working variables as tests write them (solve/search_problem.h).

#include "solve/search_problem.h"

namespace iastudio::test {

/// A variable with one goal (a curve of its own) in [lo, hi].
inline SearchVariable withGoal(double goal, long lo = 1, long hi = kNoBound) {
  SearchVariable v;
  v.lo = lo, v.hi = hi;
  v.goals.push_back({goal, 1, 0});
  return v;
}

}  // namespace iastudio::test
