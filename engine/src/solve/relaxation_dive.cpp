#include "solve/relaxation_dive.h"

#include <algorithm>
#include <cmath>

#include "solve/feasibility_dive.h"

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
                                                const Eliminated& reduced,
                                                const std::vector<double>& relaxed, double cap,
                                                const SearchLimits& limits) {
  const size_t n = std::min(relaxed.size(), reduced.originalVariables);
  Eliminated boxed = reduced;
  std::vector<long> rounded(n);
  for (size_t k = 0; k < n; ++k) {
    const SearchVariable& v = reduced.problem.vars[k];
    rounded[k] = std::abs(relaxed[k]) < kLargest ? std::clamp(std::lround(relaxed[k]), v.lo, v.hi)
                                                 : std::clamp(0L, v.lo, v.hi);
  }
  // Each parity row's helper at the value its row then asks (the dive's own hints do the same).
  const std::vector<long> hints = extendPoint(problem, rounded);
  for (size_t w = 0; w < std::size(kWidths); ++w) {
    if (limits.stop()) return std::nullopt;
    for (size_t k = 0; k < n; ++k) {
      const SearchVariable& v = reduced.problem.vars[k];
      if (!(std::abs(relaxed[k]) < kLargest)) continue;  // its own domain
      const long width = kWidths[w];
      const long lo = static_cast<long>(std::floor(relaxed[k] + kNear)) - width;
      const long hi = static_cast<long>(std::ceil(relaxed[k] - kNear)) + width;
      boxed.problem.vars[k].lo = std::max(v.lo, std::min(lo, hi));
      boxed.problem.vars[k].hi = std::min(v.hi, std::max(lo, hi));
      if (boxed.problem.vars[k].lo > boxed.problem.vars[k].hi)
        boxed.problem.vars[k].lo = v.lo, boxed.problem.vars[k].hi = v.hi;
    }
    SearchLimits attempt = limits;
    const auto now = SolveClock::now();
    if (limits.deadline > now)
      attempt.deadline = now + (limits.deadline - now) / static_cast<long>(std::size(kWidths) - w);
    attempt.nodes = kNodes + kNodesPerVariable * static_cast<long>(n);
    const SearchResult r = feasibilityDive(boxed, cap, attempt, &hints);
    if (r.best) return r.best;
  }
  return std::nullopt;
}

}  // namespace iastudio
