#pragma once
// Private: a first integer point by weighted local search, for parts where the dive thrashes.
//
// The dive (feasibility_dive.h) decides variables one after another and backtracks
// chronologically: on a large part whose contradictions show only a few hundred decisions after
// their cause (a fixed curve at one end of a chain of mapped faces, an upper bound at the other)
// it never gets past them. This search changes a whole point instead, in the manner of
// Luteberget and Sartor's "Feasibility Jump" (2023): it starts from each variable's best value,
// and repeatedly moves one variable to the value that most lowers the weighted violation of the
// rows it is in; when no move lowers it, the violated rows weigh more. On the eliminated system
// (equality_elimination.h) every dependent variable is an affine function of the free ones, so
// the search moves free variables only and the equalities hold by construction; what is left to
// satisfy are ranges (a dependent's bounds, the inequality rows) and parities.
//
// It proves nothing: it either finds a point, or returns the least violated point it saw (good
// hints for a dive).

#include <optional>
#include <vector>

#include "solve/equality_elimination.h"
#include "solve/search_limits.h"

namespace iastudio {

/// The local search's system eliminates equalities up to this long (longer ones stay rows it
/// repairs like any range): pass it to eliminateEqualities with keepOriginalRows off.
constexpr size_t kJumpPivotRow = 64;

struct JumpResult {
  std::optional<std::vector<long>> point;  ///< a point of the problem's own variables
  std::vector<long> hints;                 ///< per variable of the eliminated system: best seen
  size_t violatedRows = 0;                 ///< at `hints`
  long moves = 0;
};

/// `reduced` must be eliminated without its original rows kept (each dependent in its defining
/// row only). `start` has a value per variable of the eliminated system; with a finite `cap` every
/// goal's ratio is kept at most `cap` as well. `limits.nodes` bounds the steps (a move or a
/// reweighting each).
[[nodiscard]] JumpResult feasibilityJump(const Eliminated& reduced, const std::vector<long>& start,
                                         double cap, const SearchLimits& limits);

}  // namespace iastudio
