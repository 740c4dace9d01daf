#pragma once
// Private: Mitchell's level method made exact on the integers, for small and middle-sized parts.
//
// Each goal member of each variable is one entry of the ratio vector. Level by level, from the
// top: with every unsettled entry capped at t (the largest unsettled ratio of the point), a
// complete dive (feasibility_dive.h) on the capped box either finds a point whose unsettled
// entries are all below t (the point is better: take it, and bisect between the proved floor
// and t) or proves that none exists, so t is the level. Then each entry at t is tried alone
// below t: those that cannot go below are forced, and in every point as good as this one they
// sit at t. When the others can all go below t together, the level is settled exactly: forced
// entries keep "at most t", the rest "below t" for every later level, and the next level starts.
// When they cannot (two entries of which either, but not both, can leave t: which one stays is
// a choice later levels decide), the lexicographic branch and bound finishes the search inside
// the levels settled so far, where its bound is far tighter than on the whole problem.
//
// A box no check decides (a dive; where it pauses undecided, the rows near the variables the
// point must move, alone (local_box_search.h), then the box's continuous relaxation and dives
// near it; then lp_solve) ends the proof, not the search: after the branch and bound, an undecided
// box counts as empty, so a level stays where no check could lower it and the next one starts, as
// IIA's own heuristic levels do. Stopped then reports the levels settled with proof.
//
// Every capped box is a finite domain per entry, which is what makes propagation strong there;
// the branch and bound's bound (each variable's best ratio alone) is weak on rows that couple
// goals against each other, where it proved nothing on 24 variables in 200,000 nodes.

#include "solve/lexicographic_search.h"
#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

struct LevelSearchLimits {
  SearchLimits limits;         ///< the whole search's deadline and interrupt
  long nodesPerCheck = 20000;  ///< each capped box's dive; beyond it the search stops unproved
  long fallbackNodes = 20000;  ///< the branch and bound when a level cannot be settled
  /// lp_solve decides boxes the dive cannot on parts up to this size only: on larger ones its
  /// model takes longer to build than a box's share of the time (component_solver.cpp).
  size_t lpVariables = 5000;
  /// A box the dive leaves undecided after `quickNodes` (plus one per variable) is tried at the
  /// integer points near its continuous relaxation (relaxation_point.h, relaxation_dive.h)
  /// before the dive goes on, where the caller found the relaxation worth factorising.
  bool relaxation = false;
  long quickNodes = 2000;
};

/// Where a search stopped: domains that every point as good as its best one keeps (the settled
/// levels and the cap at the level it stopped on), and how many ratio entries, from the top of
/// the vector, they settle (each forced entry at its level, every other one below it).
struct LevelSearchState {
  std::vector<std::pair<long, long>> domains;
  size_t settledEntries = 0;
  /// The search went through every level, past where its proof ended: its point is settled
  /// level by level as far as the checks could tell.
  bool throughEveryLevel = false;
};

/// From `start` (a point of `problem`), the lexicographic optimum: Optimal with the optimum,
/// or Stopped with the best point found (never worse than `start`) and, with `stopped`, where
/// it stopped. `nodes` counts dive nodes.
[[nodiscard]] SearchResult levelSearch(const SearchProblem& problem, const std::vector<long>& start,
                                       const LevelSearchLimits& limits,
                                       LevelSearchState* stopped = nullptr);

}  // namespace iastudio
