#include "solve/relaxation_dive.h"

#include <algorithm>
#include <cmath>

#include "solve/equality_elimination.h"
#include "solve/feasibility_dive.h"
#include "solve/row_components.h"

namespace iastudio {

namespace {
constexpr int kWidths[] = {1, 2, 3};
// A relaxed value this close to an integer counts as that integer.
constexpr double kNear = 1e-3;
// Nodes per width: fixed, plus per variable (a box with a point took 2,500-4,400 nodes on
// 6,821 variables; one without thrashes on through 350,000).
constexpr long kNodes = 2000;
constexpr long kNodesPerVariable = 1;
// Relaxed values beyond this are left unboxed (a free variable far out: no box to speak of).
constexpr double kLargest = 1e15;
}  // namespace

std::optional<std::vector<long>> relaxationDive(const SearchProblem& problem,
                                                const std::vector<double>& relaxed, double cap,
                                                const SearchLimits& limits) {
  const size_t n = std::min(relaxed.size(), problem.vars.size());
  std::vector<long> rounded(problem.vars.size());
  for (size_t k = 0; k < problem.vars.size(); ++k) {
    const SearchVariable& v = problem.vars[k];
    rounded[k] = k < n && std::abs(relaxed[k]) < kLargest
                     ? std::clamp(std::lround(relaxed[k]), v.lo, v.hi)
                     : std::clamp(0L, v.lo, v.hi);
  }
  SearchProblem boxed = problem;
  for (size_t w = 0; w < std::size(kWidths); ++w) {
    if (limits.stop()) return std::nullopt;
    for (size_t k = 0; k < n; ++k) {
      const SearchVariable& v = problem.vars[k];
      if (!(std::abs(relaxed[k]) < kLargest)) continue;  // its own domain
      const long width = kWidths[w];
      const long lo = static_cast<long>(std::floor(relaxed[k] + kNear)) - width;
      const long hi = static_cast<long>(std::ceil(relaxed[k] - kNear)) + width;
      boxed.vars[k].lo = std::max(v.lo, std::min(lo, hi));
      boxed.vars[k].hi = std::min(v.hi, std::max(lo, hi));
      if (boxed.vars[k].lo > boxed.vars[k].hi) boxed.vars[k].lo = v.lo, boxed.vars[k].hi = v.hi;
    }
    // Rows no point of the box can break are left out, and what is left falls apart into
    // pieces that dive one by one: in one dive over all of them, a conflict in one corner
    // backtracks through choices made everywhere else (assembly-free-250x8 optimal in 8.9 s
    // this way, 11.5 s with one dive over the whole box).
    std::vector<long> x(problem.vars.size());
    size_t left = problem.vars.size();
    bool found = true;
    for (const RowComponent& piece : rowComponents(withoutUnbreakableRows(boxed))) {
      const size_t size = piece.problem.vars.size();
      SearchLimits attempt = limits;
      const auto now = SolveClock::now();
      // This width's share of the time left, and the piece's share of that by size.
      if (limits.deadline > now)
        attempt.deadline = now + (limits.deadline - now) /
                                     static_cast<long>(left * (std::size(kWidths) - w)) *
                                     static_cast<long>(size);  // divided first: no overflow
      left -= size;
      attempt.nodes = kNodes + kNodesPerVariable * static_cast<long>(size);
      std::vector<long> pieceRounded;
      for (int k : piece.vars) pieceRounded.push_back(rounded[static_cast<size_t>(k)]);
      // Each parity row's helper at the value its row then asks (the dive's own hints do too).
      const std::vector<long> hints = extendPoint(piece.problem, pieceRounded);
      const SearchResult r =
          feasibilityDive(eliminateEqualities(piece.problem), cap, attempt, &hints);
      if (!r.best) {
        found = false;
        break;
      }
      for (size_t i = 0; i < piece.vars.size(); ++i)
        x[static_cast<size_t>(piece.vars[i])] = (*r.best)[i];
    }
    if (found) return x;
  }
  return std::nullopt;
}

}  // namespace iastudio
