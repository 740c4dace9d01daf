#pragma once
// Private: the lexicographic optimum of a T-join by cancelling improving cycles, for the parity
// join (parity_join.h) when its exact weights would need thousands of bits (goals that all
// differ: each distinct ratio is a level of its own).
//
// Why it is exact: the symmetric difference of two T-joins is a union of edge-disjoint cycles
// (every row node even; the free node then is too), and with the parity join's super-increasing
// weights the cost change of flipping them is the sum of each cycle's. So a T-join that is not
// optimal has a cycle whose flip alone improves it. Flipping an edge removes the ratios of its
// current value and adds those of the other; a cycle improves the ratio vector when the largest
// value that changes is a removed one. When no value added by one edge equals (within the
// ratio tolerance) a value removed by another, that largest value V belongs to one edge e* and
// every value the cycle adds lies below V: the rest of the cycle is a path between e*'s ends
// over edges whose largest added value is below V. The search looks for exactly those paths
// (the minimax path, Dijkstra with max instead of sum), flips each one found, and ends when no
// edge has one; with no such ties left, the join is then the optimum. With ties the flips still
// improve the point, but the end is not a proof.

#include <vector>

#include "solve/search_limits.h"

namespace iastudio {

/// One variable that can change the parity of its rows: an edge between them.
struct JoinEdge {
  int a = -1, b = -1;              ///< its odd rows (b: the free node when it has one)
  std::vector<double> stay, move;  ///< its goals' ratios at its best value and at the other
};

enum class JoinCycles {
  Optimal,  ///< no improving cycle is left and no tie can hide one: the join is optimal
  Settled,  ///< no improving cycle of the kind searched is left; ties leave it unproved
  Stopped,  ///< the limits ended the search: a better join, not the best
};

/// Flips improving cycles of the T-join `moves` (1: the edge's variable takes its other value)
/// over a graph of `nodes` nodes until none is left or the limits stop it.
[[nodiscard]] JoinCycles cancelImprovingCycles(const std::vector<JoinEdge>& edges, size_t nodes,
                                               std::vector<char>& moves,
                                               const SearchLimits& limits);

}  // namespace iastudio
