#pragma once
// Private: presolve's one step that keeps fewer points (presolve.h): goal-less variables bounded
// on the side where larger values only help their rows.

#include <cstddef>

#include "solve/search_problem.h"

namespace iastudio {

/// Caps the free side of each goal-less variable that only helps its rows on that side (every
/// row it is in bounded only where a larger value of it moves the sum away: a lower bound at a
/// positive coefficient, an upper one at a negative; or the mirror image). Whatever the other
/// variables' values in their domains, each row holds once the variable reaches its row's need,
/// so a point with it above max(its bound, every need) + 1 is still a point with it two less: the
/// same parity, every row still held, and no ratio changed (it has no goal). Points are lost,
/// optima and infeasibility are not. Unbounded, such a column gives the exact searches an endless
/// branch: a 23-variable part of random-unit-local-30-1006 (a goal-less curve in two paved faces'
/// rows) was left unproved after 0.6 s; capped, it is proved in 1 ms. Each cap uses the domains as
/// they stand, earlier caps included (a point is brought under the caps one variable at a time in
/// the same order). The bound is kGoallessCapMargin past the largest need. Returns how many were
/// capped.
[[nodiscard]] size_t capGoallessColumns(SearchProblem& p);

}  // namespace iastudio
