#pragma once
// Private: a level search's box (level_search.h) decided on the rows near where its point must
// change, alone.
//
// A box asks for the current point's top entries below their level: the variables the point has
// outside the box must move, and mostly only a few rows around them matter. A dive over the
// whole part wanders over thousands of unrelated choices instead. Two searches on breadth-first
// neighbourhoods of those variables (32, 128 and 512 variables, whole rows at a time):
//  - refuted(): each neighbourhood with only the rows wholly inside it. Any subset of the rows is
//    a relaxation of the box, so a neighbourhood with no integer point (a dive exhausts its
//    tree) proves the box empty (random-general-local-300-1076: a box that 20,000 dive nodes,
//    the relaxation and lp_solve left undecided, refuted in 3 ms);
//  - pointNear(): each neighbourhood with every other variable held at the point, so every row
//    it touches keeps the held values as constants; a point of it is a point of the box
//    (assembly-120x6: points that the dive over 2,386 variables found in 11 ms each).
// Neither proves anything when it fails: the caller's dive goes on.

#include <optional>
#include <utility>
#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

class LocalBoxSearch {
 public:
  explicit LocalBoxSearch(const SearchProblem& problem);

  /// Whether the rows near `seeds` (variables of the problem), in domains `box` (one per
  /// variable), alone have no integer point: a proof that `box` has none. False proves nothing.
  [[nodiscard]] bool refuted(const std::vector<std::pair<long, long>>& box,
                             const std::vector<int>& seeds, const SearchLimits& limits);

  /// A point of the problem in `box` that differs from `x` (a point of the problem, inside the
  /// box except at `seeds`) only near the seeds, or none.
  [[nodiscard]] std::optional<std::vector<long>> pointNear(
      const std::vector<std::pair<long, long>>& box, const std::vector<int>& seeds,
      const std::vector<long>& x, const SearchLimits& limits);

 private:
  /// Breadth-first neighbourhoods of the seeds, each size in turn: `visit` gets the members so
  /// far and returns whether to stop.
  template <typename Visit>
  void grow(const std::vector<int>& seeds, const SearchLimits& limits, Visit visit);
  /// The members' variables with their domains in the box.
  std::vector<SearchVariable> variablesInBox(const std::vector<int>& members,
                                             const std::vector<std::pair<long, long>>& box) const;
  /// The rows with a term in the members, sorted.
  std::vector<int> rowsNear(const std::vector<int>& members) const;

  const SearchProblem& p_;
  std::vector<size_t> rowsStart_;  ///< per variable, its rows: rows_[rowsStart_[v] ...]
  std::vector<int> rows_;
  std::vector<int> local_;  ///< per variable: its number in the neighbourhood, -1 outside
  std::vector<char> rowSeen_;
};

}  // namespace iastudio
