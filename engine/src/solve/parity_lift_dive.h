#pragma once
// Private: a first point of a part with parity rows by its parity lift (parity_lift.h): one
// residue r chosen, then the coarse problem over y (x = r + 2y), which has no parity rows, is
// searched: with a relaxation's point, by the dives in boxes around it halved
// (relaxation_dive.h); without, by a dive on each piece the coarse rows still join (a paved
// face's "at least 4" no longer joins anything once its curves are at least 1). On a generated
// assembly of 500 blocks in 10 layers with no curve fixed (a part of 21,269 classes) it gives
// the first point where the dives on the problem itself found none in 20 s. Or by local search,
// residues chosen at the parities of a point of the rows without theirs (jump()).

#include <optional>
#include <vector>

#include "solve/equality_elimination.h"
#include "solve/parity_lift.h"
#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

class ParityLiftDive {
 public:
  /// Made once per part: the parity equations and the elimination the residue choices
  /// propagate over (the problem with its parity rows as plain ranges: the same pivots as the
  /// coarse problem's own elimination, which depends on the terms only).
  explicit ParityLiftDive(const SearchProblem& problem);

  struct Outcome {
    std::optional<std::vector<long>> x;  ///< a point of the problem, checked
    bool refuted = false;                ///< proved: no point with every ratio under the cap
  };

  /// A point with every ratio at most `cap`, the free residues at the parities of `reference`;
  /// near `relaxed` (a value per variable) where given. Dives get `nodesPerVariable` nodes a
  /// variable of their piece, and the time by the pieces' sizes.
  [[nodiscard]] Outcome dive(double cap, const std::vector<long>& reference,
                             const std::vector<double>* relaxed, const SearchLimits& limits,
                             long nodesPerVariable) const;

  /// A point with every ratio at most `cap` by local search (feasibility_jump.h), twice: from
  /// `start` over the rows without their parities (on half the time), then from the point found
  /// there over the coarse problem of its lift (the free residues at its own parities), each on
  /// the limits' steps. Near a relaxation's point the first is quick, and the second starts at a
  /// point that breaks only the rows around the residues the parity equations changed.
  [[nodiscard]] Outcome jump(double cap, const std::vector<long>& start,
                             const SearchLimits& limits);

 private:
  const SearchProblem& problem_;
  std::vector<ParityEquation> equations_;
  Eliminated ranges_;
  std::optional<Eliminated> rangesForJump_;  ///< ranges_'s rows eliminated for jump(), made once
};

}  // namespace iastudio
