#include "solve/parity_lift_dive.h"

#include <cmath>

#include "solve/feasibility_dive.h"
#include "solve/feasibility_jump.h"
#include "solve/relaxation_dive.h"
#include "solve/row_components.h"

namespace iastudio {

namespace {

SearchProblem withRangesForParities(SearchProblem p) {
  for (SearchRow& row : p.rows) row.even = false, row.residue = 0;
  return p;
}

}  // namespace

ParityLiftDive::ParityLiftDive(const SearchProblem& problem)
    : problem_(problem),
      equations_(parityEquations(problem)),
      ranges_(eliminateEqualities(withRangesForParities(problem))) {}

ParityLiftDive::Outcome ParityLiftDive::dive(double cap, const std::vector<long>& reference,
                                             const std::vector<double>* relaxed,
                                             const SearchLimits& limits,
                                             long nodesPerVariable) const {
  Outcome out;
  const SearchProblem& p = problem_;
  const ParityLift lift = liftParities(p, equations_, reference, cap, &ranges_.problem, &limits);
  out.refuted = lift.contradiction;
  if (lift.contradiction || lift.empty) return out;
  std::vector<long> y(p.vars.size());
  if (relaxed) {
    std::vector<double> halved(p.vars.size());
    for (size_t k = 0; k < halved.size(); ++k) halved[k] = ((*relaxed)[k] - lift.residue[k]) / 2;
    std::optional<std::vector<long>> found = relaxationDive(lift.coarse, halved, INFINITY, limits);
    if (!found) return out;
    y = std::move(*found);
  } else {
    const std::vector<long> hints = coarsePoint(lift, reference);
    size_t left = p.vars.size();
    for (const RowComponent& piece : rowComponents(withoutUnbreakableRows(lift.coarse))) {
      if (limits.stop()) return out;
      const Eliminated coarse = eliminateEqualities(piece.problem);
      if (coarse.infeasible) return out;
      SearchLimits pieceLimits = limits;
      const size_t size = piece.problem.vars.size();
      pieceLimits.nodes = nodesPerVariable * static_cast<long>(size) + 1000;
      const auto now = SolveClock::now();
      if (limits.deadline > now)  // a share of the time by size (divided first: no overflow)
        pieceLimits.deadline =
            now + (limits.deadline - now) / static_cast<long>(left) * static_cast<long>(size);
      left -= size;
      std::vector<long> pieceHints;
      for (int k : piece.vars) pieceHints.push_back(hints[static_cast<size_t>(k)]);
      const SearchResult r = feasibilityDive(coarse, INFINITY, pieceLimits, &pieceHints);
      if (!r.best) return out;
      for (size_t i = 0; i < piece.vars.size(); ++i)
        y[static_cast<size_t>(piece.vars[i])] = (*r.best)[i];
    }
  }
  std::vector<long> x = liftedPoint(lift, y);
  if (satisfies(p, x)) out.x = std::move(x);
  return out;
}

ParityLiftDive::Outcome ParityLiftDive::jump(double cap, const std::vector<long>& start,
                                             const SearchLimits& limits) {
  Outcome out;
  const SearchProblem& p = problem_;
  if (!rangesForJump_)
    rangesForJump_ = eliminateEqualities(withRangesForParities(p), false, kJumpPivotRow);
  const auto began = SolveClock::now();
  SearchLimits half = limits;
  if (limits.deadline > began) half.deadline = began + (limits.deadline - began) / 2;
  // Without parity rows the eliminated system has no variables beyond the problem's own.
  const JumpResult ranges = feasibilityJump(*rangesForJump_, start, cap, half);
  if (!ranges.point || limits.stop()) return out;
  const std::vector<long>& z = *ranges.point;
  const ParityLift lift = liftParities(p, equations_, z, cap, &ranges_.problem, &limits);
  out.refuted = lift.contradiction;
  if (lift.contradiction || lift.empty) return out;
  const Eliminated coarse = eliminateEqualities(lift.coarse, false, kJumpPivotRow);
  if (coarse.infeasible) return out;
  const JumpResult y =
      feasibilityJump(coarse, extendPoint(lift.coarse, coarsePoint(lift, z)), INFINITY, limits);
  if (!y.point) return out;
  std::vector<long> x = liftedPoint(lift, *y.point);
  if (satisfies(p, x)) out.x = std::move(x);
  return out;
}

}  // namespace iastudio
