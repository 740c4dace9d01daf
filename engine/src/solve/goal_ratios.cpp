#include "solve/goal_ratios.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>

#include "iastudio/ratio.h"

namespace iastudio {

namespace {

long columnValue(const GoalMember& m, long x) { return m.scale * x + m.offset; }

/// The X with column value c for this member (c = scale * X + offset, scale = +-1).
long valueFor(const GoalMember& m, long c) { return m.scale * (c - m.offset); }

/// Nearest value to `target` in [lo, hi] of the parity (-1 any); the domain is not empty.
long nearest(long target, long lo, long hi, int parity) {
  long x = std::clamp(target, lo, hi);
  if (parity >= 0 && (x & 1L) != parity) {
    if (x + 1 <= hi && (x - 1 < lo || target > x)) return x + 1;
    if (x - 1 >= lo) return x - 1;
    return x + 1;  // lo == hi of the wrong parity cannot happen on a normalised domain
  }
  return x;
}

/// Lexicographically better sorted ratios; ties to the value closer to `middle`, then smaller.
bool better(const SearchVariable& v, long a, long b, double middle) {
  if (const int c = compareValues(v, a, b); c != 0) return c < 0;
  const double da = std::abs(static_cast<double>(a) - middle);
  const double db = std::abs(static_cast<double>(b) - middle);
  if (da != db) return da < db;
  return a < b;
}

}  // namespace

int compareValues(const SearchVariable& v, long a, long b) {
  if (v.goals.empty()) return 0;
  if (v.goals.size() == 1)
    return compareRatios(goalRatio(v.goals[0].goal, columnValue(v.goals[0], a)),
                         goalRatio(v.goals[0].goal, columnValue(v.goals[0], b)));
  thread_local std::vector<double> ra, rb;
  ra.clear(), rb.clear();
  appendRatios(v, a, ra), appendRatios(v, b, rb);
  std::sort(ra.begin(), ra.end(), std::greater<>());
  std::sort(rb.begin(), rb.end(), std::greater<>());
  return compareRatioVectors(ra, rb);
}

void appendRatios(const SearchVariable& v, long x, std::vector<double>& out) {
  for (const GoalMember& m : v.goals) out.push_back(goalRatio(m.goal, columnValue(m, x)));
}

double maxRatio(const SearchVariable& v, long x) {
  double worst = 1;
  for (const GoalMember& m : v.goals) worst = std::max(worst, goalRatio(m.goal, columnValue(m, x)));
  return worst;
}

std::vector<double> sortedRatios(const SearchVariable& v, long x) {
  std::vector<double> f;
  appendRatios(v, x, f);
  std::sort(f.begin(), f.end(), std::greater<>());
  return f;
}

std::pair<long, long> withParity(long lo, long hi, int parity) {
  if (parity < 0) return {lo, hi};
  if ((lo & 1L) != parity) ++lo;
  if ((hi & 1L) != parity) --hi;
  return {lo, hi};
}

long bestValue(const SearchVariable& v, long lo, long hi, int parity) {
  std::tie(lo, hi) = withParity(lo, hi, parity);
  if (v.goals.empty()) return nearest(0, lo, hi, parity);
  if (v.goals.size() == 1) {
    // One unimodal ratio: its best integer, then the nearest allowed values on either side.
    const GoalMember& m = v.goals[0];
    const double g = m.goal;
    long c = std::max(1L, static_cast<long>(std::floor(std::min(g, 1e15))));
    if (goalRatio(g, c + 1) < goalRatio(g, c)) ++c;
    const long x = valueFor(m, c);
    long below = std::min(x, hi), above = std::max(x, lo);
    if (parity >= 0 && (below & 1L) != parity) --below;
    if (parity >= 0 && (above & 1L) != parity) ++above;
    if (below < lo) return above;
    if (above > hi) return below;
    return better(v, above, below, static_cast<double>(x)) ? above : below;
  }
  // A member's ratio is infinite where its column value is below 1 (X below 1 - offset at scale
  // +1, above offset - 1 at -1), and fewer infinite entries come first in the sorted vector: the
  // best X lies in a region of [lo, hi] where the most members are finite. The regions change
  // only at those thresholds; in each such region the best X lies within its finite members'
  // goals, where their largest ratio falls then rises: ternary search its valley, then every
  // value around it is compared exactly. (Usually one region holds every member finite; a class
  // whose domain keeps some member at 0 or below is the case this looks for the others in.)
  double everyLo = INFINITY, everyHi = -INFINITY;  // where all the goals sit in X
  for (const GoalMember& m : v.goals) {
    const double at = m.scale * (m.goal - static_cast<double>(m.offset));
    everyLo = std::min(everyLo, at), everyHi = std::max(everyHi, at);
  }
  const double middle = 0.5 * (everyLo + everyHi);
  // Reused: the dives ask for a class's best value at every node.
  thread_local std::vector<long> starts, candidates;
  thread_local std::vector<size_t> counts;
  starts.assign(1, lo);
  for (const GoalMember& m : v.goals) {
    const long t = m.scale > 0 ? 1 - m.offset : m.offset;  // a region starts at t
    if (t > lo && t <= hi) starts.push_back(t);
  }
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  auto finite = [&](const GoalMember& m, long x) { return columnValue(m, x) >= 1; };
  auto regionEnd = [&](size_t k) { return k + 1 < starts.size() ? starts[k + 1] - 1 : hi; };
  // A region of one value of the other parity holds no value the parity allows.
  auto allowed = [&](size_t k) {
    return parity < 0 || regionEnd(k) > starts[k] || (starts[k] & 1L) == parity;
  };
  size_t most = 0;
  counts.assign(starts.size(), 0);
  for (size_t k = 0; k < starts.size(); ++k) {
    for (const GoalMember& m : v.goals) counts[k] += finite(m, starts[k]);
    if (allowed(k)) most = std::max(most, counts[k]);
  }
  candidates.clear();
  for (size_t k = 0; k < starts.size() && most > 0; ++k) {
    if (counts[k] != most || !allowed(k)) continue;
    const long rLo = starts[k], rHi = regionEnd(k);
    double goalLo = INFINITY, goalHi = -INFINITY;
    for (const GoalMember& m : v.goals)
      if (finite(m, rLo)) {
        const double at = m.scale * (m.goal - static_cast<double>(m.offset));
        goalLo = std::min(goalLo, at), goalHi = std::max(goalHi, at);
      }
    auto largest = [&](long x) {
      double f = 0;
      for (const GoalMember& m : v.goals)
        if (finite(m, rLo)) f = std::max(f, goalRatio(m.goal, columnValue(m, x)));
      return f;
    };
    long a = std::max(rLo, static_cast<long>(std::floor(std::max(goalLo, -1e15))) - 1);
    long b = std::min(rHi, static_cast<long>(std::ceil(std::min(goalHi, 1e15))) + 1);
    a = std::min(a, rHi), b = std::max(b, rLo);
    while (b - a > 3) {
      const long m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
      const double f1 = largest(m1), f2 = largest(m2);
      if (f1 < f2)
        b = m2;
      else if (f2 < f1)
        a = m1;
      else
        a = m1, b = m2;
    }
    for (long x = std::max(a - 1, rLo); x <= std::min(b + 1, rHi); ++x) candidates.push_back(x);
    candidates.push_back(rLo), candidates.push_back(rHi);
  }
  candidates.push_back(lo), candidates.push_back(hi);
  long best = nearest(candidates.front(), lo, hi, parity);
  for (long c : candidates) {
    const long x = nearest(c, lo, hi, parity);
    if (better(v, x, best, middle)) best = x;
  }
  return best;
}

std::pair<long, long> valuesUnderCap(const SearchVariable& v, double cap) {
  long lo = -kNoBound, hi = kNoBound;
  if (std::isinf(cap)) return {lo, hi};
  const double limit = cap * (1 + 1e-12);
  for (const GoalMember& m : v.goals) {
    // Column values c >= 1 with ratio(goal, c) <= limit: an interval around the best c, from
    // ceil(goal / limit) to floor(goal * limit), each end checked by the ratio itself.
    const double g = m.goal;
    long best = std::max(1L, static_cast<long>(std::floor(std::min(g, 1e15))));
    if (goalRatio(g, best + 1) < goalRatio(g, best)) ++best;
    if (goalRatio(g, best) > limit) return {1, 0};  // even the best value breaks the cap
    long cLo = std::clamp(static_cast<long>(std::ceil(g / limit)), 1L, best);
    while (cLo < best && goalRatio(g, cLo) > limit) ++cLo;
    while (cLo > 1 && goalRatio(g, cLo - 1) <= limit) --cLo;
    const double top = g * limit;
    long cHi = kNoBound;
    if (top < static_cast<double>(kNoBound)) {
      cHi = std::max(best, static_cast<long>(std::floor(top)));
      while (cHi > best && goalRatio(g, cHi) > limit) --cHi;
      while (cHi < kNoBound && goalRatio(g, cHi + 1) <= limit) ++cHi;
    }
    long xLo = valueFor(m, cLo);
    long xHi = cHi >= kNoBound ? (m.scale > 0 ? kNoBound : -kNoBound) : valueFor(m, cHi);
    if (xLo > xHi) std::swap(xLo, xHi);
    lo = std::max(lo, xLo), hi = std::min(hi, xHi);
  }
  return {lo, hi};
}

bool satisfies(const SearchProblem& p, const std::vector<long>& x) {
  for (size_t k = 0; k < p.vars.size(); ++k) {
    const SearchVariable& v = p.vars[k];
    if (x[k] < v.lo || x[k] > v.hi) return false;
    if (v.parity >= 0 && (x[k] & 1L) != v.parity) return false;
  }
  for (const SearchRow& r : p.rows) {
    __int128 s = 0;
    for (const auto& [k, a] : r.terms) s += static_cast<__int128>(a) * x[static_cast<size_t>(k)];
    if (s < r.lo || s > r.hi) return false;
    if (r.even && static_cast<int>(s & 1) != r.residue) return false;
  }
  return true;
}

}  // namespace iastudio
