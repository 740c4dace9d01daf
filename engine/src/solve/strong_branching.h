#pragma once
// Private: a first integer point of a small mixed-integer program, or the proof that it has none,
// by a depth-first branch and bound of our own on lp_solve's continuous relaxation (ilp.h's
// WarmRelaxation) with strong branching: at each node up to a few of the most fractional
// columns are tried both ways on the relaxation first; a side without a relaxed point tightens
// the node's bound for good, both sides without one close the node, and else the column whose
// sides leave the fewest fractional columns is branched on. lp_solve's own branch and bound
// takes the lowest-indexed fractional column and cannot learn that a branch is empty before it
// has searched it: on 21 of the level method's boxes of random parts of 34-78 variables it left
// 7 undecided after 2 s each (with any of its node rules), which this decides in 0.1-0.5 s (CBC,
// with its own strong branching, at or near its root), and the other 14 took it 0.4-120 ms
// where this takes 1.3-9 ms.

#include "solve/ilp.h"
#include "solve/search_limits.h"

namespace iastudio {

/// Optimal: `x` is an integer point of `model` (the first found; the objective only steers the
/// relaxations); Infeasible: none exists (every node's relaxation closed); TimeLimit: the limits
/// ran out first; Error: lp_solve could not build the model.
[[nodiscard]] IlpResult strongBranchingPoint(const IlpModel& model, const SearchLimits& limits);

}  // namespace iastudio
