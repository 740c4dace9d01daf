#include "solve/feasibility_jump.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include "solve/goal_ratios.h"

namespace iastudio {

namespace {

// Violated rows looked at per move, and variables of each.
constexpr int kSampledRows = 8;
constexpr int kSampledTerms = 6;
constexpr double kOpen = 1e300;

/// One range to keep, over the free variables: lo <= constant + sum(a t) <= hi, and the sum's
/// parity when `parity` >= 0.
struct Range {
  std::vector<std::pair<int, long>> terms;  // (free variable index, coefficient)
  __int128 constant = 0;
  double lo = -kOpen, hi = kOpen;
  int parity = -1;
};

double violation(const Range& r, __int128 value) {
  const double v = static_cast<double>(value);
  double out = v < r.lo ? r.lo - v : (v > r.hi ? v - r.hi : 0);
  if (r.parity >= 0 && static_cast<int>(value & 1) != r.parity) out += 1;
  return out;
}

class JumpSearch {
 public:
  JumpSearch(const Eliminated& reduced, const std::vector<long>& start, double cap)
      : p_(reduced.problem), reduced_(reduced) {
    const size_t n = p_.vars.size();
    freeIndex_.assign(n, -1);
    for (size_t k = 0; k < n; ++k) {
      long lo = p_.vars[k].lo, hi = p_.vars[k].hi;
      if (std::isfinite(cap) && !p_.vars[k].goals.empty()) {
        const auto [clo, chi] = valuesUnderCap(p_.vars[k], cap);
        lo = std::max(lo, clo), hi = std::min(hi, chi);
      }
      std::tie(lo, hi) = withParity(lo, hi, p_.vars[k].parity);
      domains_.push_back({lo, hi});
      if (lo > hi) {  // no value under the cap: nothing to search
        empty_ = true;
        return;
      }
      if (reduced.dependent[k]) continue;
      freeIndex_[k] = static_cast<int>(freeVars_.size());
      freeVars_.push_back(static_cast<int>(k));
      const long s = std::clamp(k < start.size() ? start[k] : 0L, lo, hi);
      value_.push_back(fitParity(static_cast<int>(k), s));
    }
    definition_.assign(n, -1);
    for (const SearchRow& row : p_.rows) {
      int dependent = -1, dependents = 0;
      long s = 0;
      for (const auto& [k, a] : row.terms)
        if (reduced.dependent[static_cast<size_t>(k)]) dependent = k, s = a, ++dependents;
      // Only a defining row holds a dependent, once, with coefficient +-1 (elimination's form).
      if (dependents > 1 || (dependents == 1 && (row.lo != row.hi || (s != 1 && s != -1)))) {
        empty_ = true;
        return;
      }
      Range r;
      if (dependent >= 0) {
        // s d + sum(a t) = b  =>  d = s b - s sum(a t), within d's domain.
        const size_t d = static_cast<size_t>(dependent);
        r.constant = static_cast<__int128>(s) * row.lo;
        for (const auto& [k, a] : row.terms)
          if (k != dependent) r.terms.push_back({freeIndex_[static_cast<size_t>(k)], -s * a});
        r.lo = bound(domains_[d].first), r.hi = bound(domains_[d].second);
        r.parity = p_.vars[d].parity;
        definition_[d] = static_cast<int>(ranges_.size());
      } else {
        for (const auto& [k, a] : row.terms)
          r.terms.push_back({freeIndex_[static_cast<size_t>(k)], a});
        r.lo = row.lo <= -kOpenRow ? -kOpen : static_cast<double>(row.lo);
        r.hi = row.hi >= kOpenRow ? kOpen : static_cast<double>(row.hi);
        if (row.even) r.parity = row.residue;
      }
      ranges_.push_back(std::move(r));
    }
    column_.resize(freeVars_.size());
    for (size_t c = 0; c < ranges_.size(); ++c)
      for (const auto& [j, a] : ranges_[c].terms)
        column_[static_cast<size_t>(j)].push_back({static_cast<int>(c), a});
    weight_.assign(ranges_.size(), 1.0);
    lhs_.assign(ranges_.size(), 0);
    position_.assign(ranges_.size(), -1);
    for (size_t c = 0; c < ranges_.size(); ++c) {
      __int128 sum = ranges_[c].constant;
      for (const auto& [j, a] : ranges_[c].terms)
        sum += static_cast<__int128>(a) * value_[static_cast<size_t>(j)];
      lhs_[c] = sum;
      update(static_cast<int>(c));
    }
  }

  JumpResult run(const SearchLimits& limits) {
    JumpResult out;
    if (empty_) return out;
    size_t fewest = violated_.size() + 1;
    std::vector<long> best = value_;
    for (long iteration = 0; !violated_.empty(); ++iteration) {
      if (iteration >= limits.nodes || limits.stopAtStep(iteration, value_.size())) break;
      if (violated_.size() < fewest) fewest = violated_.size(), best = value_;
      Move move = bestSampledMove();
      if (move.var < 0 || move.gain <= 1e-12) {
        // A local minimum of the weighted violation: what is violated weighs more.
        for (int c : violated_) weight_[static_cast<size_t>(c)] += 1;
        continue;
      }
      apply(move.var, move.value);
      ++out.moves;
    }
    if (violated_.empty()) best = value_, fewest = 0;
    value_ = best;
    out.violatedRows = fewest;
    out.hints = fullPoint();
    if (fewest == 0) {
      std::vector<long> x(out.hints.begin(),
                          out.hints.begin() + static_cast<long>(reduced_.originalVariables));
      out.point = std::move(x);
    }
    return out;
  }

 private:
  struct Move {
    int var = -1;
    long value = 0;
    double gain = 0;
  };

  static double bound(long b) {
    if (b <= -kNoBound) return -kOpen;
    if (b >= kNoBound) return kOpen;
    return static_cast<double>(b);
  }

  long fitParity(int k, long v) const {
    const int parity = p_.vars[static_cast<size_t>(k)].parity;
    if (parity < 0 || (v & 1L) == parity) return v;
    return v + 1 <= domains_[static_cast<size_t>(k)].second ? v + 1 : v - 1;
  }

  void update(int c) {
    const bool bad = violation(ranges_[static_cast<size_t>(c)], lhs_[static_cast<size_t>(c)]) > 0;
    int& at = position_[static_cast<size_t>(c)];
    if (bad && at < 0) {
      at = static_cast<int>(violated_.size());
      violated_.push_back(c);
    } else if (!bad && at >= 0) {
      const int last = violated_.back();
      violated_[static_cast<size_t>(at)] = last;
      position_[static_cast<size_t>(last)] = at;
      violated_.pop_back();
      at = -1;
    }
  }

  /// The weighted change of violation if free variable j moved by `delta`.
  double change(int j, long delta) const {
    double out = 0;
    for (const auto& [c, a] : column_[static_cast<size_t>(j)]) {
      const Range& r = ranges_[static_cast<size_t>(c)];
      const __int128 now = lhs_[static_cast<size_t>(c)];
      out += weight_[static_cast<size_t>(c)] *
             (violation(r, now + static_cast<__int128>(a) * delta) - violation(r, now));
    }
    return out;
  }

  /// The value of free variable j that lowers the weighted violation most: the minimum of the sum
  /// of its rows' violations (convex and piecewise linear in j's value, apart from parities), by
  /// a sweep over the breakpoints, then its integer neighbours tried exactly.
  Move bestJump(int j) {
    const int k = freeVars_[static_cast<size_t>(j)];
    const long v = value_[static_cast<size_t>(j)];
    const auto [lo, hi] = domains_[static_cast<size_t>(k)];
    if (lo == hi) return {};
    events_.clear();
    double slope = 0;
    for (const auto& [c, a] : column_[static_cast<size_t>(j)]) {
      const Range& r = ranges_[static_cast<size_t>(c)];
      const double w = weight_[static_cast<size_t>(c)] * std::abs(static_cast<double>(a));
      const double now = static_cast<double>(lhs_[static_cast<size_t>(c)]);
      const double left = a > 0 ? r.lo : r.hi, right = a > 0 ? r.hi : r.lo;
      if (std::abs(left) < kOpen) {
        slope -= w;
        events_.push_back({v + (left - now) / static_cast<double>(a), w});
      }
      if (std::abs(right) < kOpen)
        events_.push_back({v + (right - now) / static_cast<double>(a), w});
    }
    double target = static_cast<double>(lo);
    if (slope < 0) {
      std::sort(events_.begin(), events_.end());
      target = static_cast<double>(hi);
      for (const auto& [t, w] : events_) {
        slope += w;
        if (slope >= 0) {
          target = t;
          break;
        }
      }
    }
    const long step = p_.vars[static_cast<size_t>(k)].parity >= 0 ? 2 : 1;
    const double clamped = std::clamp(target, static_cast<double>(lo), static_cast<double>(hi));
    const long candidates[] = {static_cast<long>(std::floor(clamped)),
                               static_cast<long>(std::ceil(clamped)), v - step, v + step};
    Move best;
    for (long t : candidates) {
      t = fitParity(k, std::clamp(t, lo, hi));
      if (t == v || t < lo || t > hi) continue;
      const double gain = -change(j, t - v);
      if (best.var < 0 || gain > best.gain) best = {j, t, gain};
    }
    return best;
  }

  Move bestSampledMove() {
    Move best;
    const size_t rows = violated_.size();
    for (int s = 0; s < kSampledRows && s < static_cast<int>(rows); ++s) {
      const int c = violated_[std::uniform_int_distribution<size_t>(0, rows - 1)(rng_)];
      const auto& terms = ranges_[static_cast<size_t>(c)].terms;
      const size_t count = terms.size();
      for (int t = 0; t < kSampledTerms && t < static_cast<int>(count); ++t) {
        const size_t at = count <= static_cast<size_t>(kSampledTerms)
                              ? static_cast<size_t>(t)
                              : std::uniform_int_distribution<size_t>(0, count - 1)(rng_);
        const Move m = bestJump(terms[at].first);
        if (m.var >= 0 && (best.var < 0 || m.gain > best.gain)) best = m;
      }
    }
    return best;
  }

  void apply(int j, long value) {
    const long delta = value - value_[static_cast<size_t>(j)];
    value_[static_cast<size_t>(j)] = value;
    for (const auto& [c, a] : column_[static_cast<size_t>(j)]) {
      lhs_[static_cast<size_t>(c)] += static_cast<__int128>(a) * delta;
      update(c);
    }
  }

  /// Every variable of the eliminated system: the free ones, and each dependent from its row.
  std::vector<long> fullPoint() const {
    std::vector<long> x(p_.vars.size(), 0);
    for (size_t j = 0; j < freeVars_.size(); ++j) x[static_cast<size_t>(freeVars_[j])] = value_[j];
    for (size_t k = 0; k < x.size(); ++k) {
      if (definition_[k] < 0) continue;
      const Range& r = ranges_[static_cast<size_t>(definition_[k])];
      __int128 sum = r.constant;
      for (const auto& [j, a] : r.terms)
        sum += static_cast<__int128>(a) * value_[static_cast<size_t>(j)];
      x[k] = clampToBound(sum);
    }
    return x;
  }

  const SearchProblem& p_;
  const Eliminated& reduced_;
  std::vector<std::pair<long, long>> domains_;  // per variable, with the cap and parity
  std::vector<int> freeIndex_, freeVars_, definition_;
  std::vector<long> value_;  // per free variable
  std::vector<Range> ranges_;
  std::vector<std::vector<std::pair<int, long>>> column_;  // per free variable: (range, a)
  std::vector<double> weight_;
  std::vector<__int128> lhs_;
  std::vector<int> violated_, position_;
  std::vector<std::pair<double, double>> events_;
  std::mt19937 rng_{20231};
  bool empty_ = false;
};

}  // namespace

JumpResult feasibilityJump(const Eliminated& reduced, const std::vector<long>& start, double cap,
                           const SearchLimits& limits) {
  JumpSearch search(reduced, start, cap);
  return search.run(limits);
}

}  // namespace iastudio
