#include "solve/domain_propagation.h"

#include <algorithm>
#include <tuple>

#include "solve/goal_ratios.h"

namespace iastudio {

namespace {

// Tightenings of one variable in one propagation beyond which its bounds are creeping: on integer
// domains that means a cycle of rows pushing a bound step by step, which on the problems here
// only happens on the way to a contradiction.
constexpr int kCreep = 40;
constexpr long kWide = 1L << 24;

/// floor(room / a) and ceil(room / a) as domain bounds. Nearly every coefficient is +-1 and
/// nearly every sum fits 64 bits: 128-bit division (a library call) only where needed.
/// Inlined into propagateRow's loop: a call per term was an eighth of the level search's time.
[[gnu::noinline]] long floorBoundSlow(__int128 room, long a) {
  if (room >= -kNoBound && room <= kNoBound) {
    const long n = static_cast<long>(room), q = n / a;
    return (n % a != 0 && ((n < 0) != (a < 0))) ? q - 1 : q;
  }
  return clampToBound(floorDiv(room, a));
}
[[gnu::always_inline]] inline long floorBound(__int128 room, long a) {
  if (a == 1) return clampToBound(room);
  if (a == -1) return clampToBound(-room);
  return floorBoundSlow(room, a);
}
[[gnu::always_inline]] inline long ceilBound(__int128 room, long a) {
  return -floorBound(-room, a);
}

}  // namespace

Propagator::Propagator(const SearchProblem& problem)
    : p_(problem),
      rows_(problem.rows.size()),
      rowsStart_(problem.vars.size() + 1, 0),
      stepLimit_(64 * (problem.vars.size() + problem.rows.size()) + 1000),
      tightenings_(problem.vars.size(), 0) {
  for (const SearchVariable& v : problem.vars) {
    const auto [lo, hi] = withParity(v.lo, v.hi, v.parity);
    domains_.push_back({lo, hi, v.parity});
  }
  for (const SearchRow& row : problem.rows)
    for (const auto& term : row.terms) ++rowsStart_[static_cast<size_t>(term.first) + 1];
  for (size_t k = 1; k < rowsStart_.size(); ++k) rowsStart_[k] += rowsStart_[k - 1];
  occurrences_.resize(rowsStart_.back());
  std::vector<size_t> next(rowsStart_.begin(), rowsStart_.end() - 1);
  for (size_t r = 0; r < problem.rows.size(); ++r)
    for (const auto& [v, a] : problem.rows[r].terms) {
      occurrences_[next[static_cast<size_t>(v)]++] = {static_cast<int>(r), a};
      account(static_cast<int>(r), a, domains_[static_cast<size_t>(v)]);
    }
}

void Propagator::account(int row, long a, const Domain& d) {
  RowState& s = rows_[static_cast<size_t>(row)];
  const long forMin = a > 0 ? d.lo : d.hi, forMax = a > 0 ? d.hi : d.lo;
  if (isUnbounded(forMin))
    ++s.minInfinite;
  else
    s.minFinite += static_cast<__int128>(a) * forMin;
  if (isUnbounded(forMax))
    ++s.maxInfinite;
  else
    s.maxFinite += static_cast<__int128>(a) * forMax;
  if (a % 2 != 0) {
    if (const int known = knownParity(d); known >= 0)
      s.fixedOddParity ^= known;
    else
      ++s.openOdd;
  }
}

void Propagator::reaccount(int row, long a, const Domain& from, const Domain& to) {
  // The term's part taken out at `from` and put back at `to`, in one pass: a bound that stays
  // finite moves the row's sum by the difference (most changes).
  RowState& s = rows_[static_cast<size_t>(row)];
  const bool up = a > 0;
  const long fromMin = up ? from.lo : from.hi, toMin = up ? to.lo : to.hi;
  const long fromMax = up ? from.hi : from.lo, toMax = up ? to.hi : to.lo;
  auto shift = [a](__int128& finite, int& infinite, long was, long is) {
    if (!isUnbounded(was) && !isUnbounded(is)) {
      finite += static_cast<__int128>(a) * (is - was);
      return;
    }
    if (isUnbounded(was))
      --infinite;
    else
      finite -= static_cast<__int128>(a) * was;
    if (isUnbounded(is))
      ++infinite;
    else
      finite += static_cast<__int128>(a) * is;
  };
  shift(s.minFinite, s.minInfinite, fromMin, toMin);
  shift(s.maxFinite, s.maxInfinite, fromMax, toMax);
  if (a % 2 != 0) {
    const int before = knownParity(from), after = knownParity(to);
    if (before >= 0) s.fixedOddParity ^= before;  // XOR adds and removes alike
    if (after >= 0) s.fixedOddParity ^= after;
    s.openOdd += (after < 0) - (before < 0);
  }
}

void Propagator::apply(int v, Domain next, bool record) {
  Domain& d = domains_[static_cast<size_t>(v)];
  if (record) trail_.push_back({v, d});
  // What the change does to a term a x, worked out once for all of the variable's rows: with
  // every bound finite before and after (nearly every change) each row's sums move by a times
  // a bound's step, and an odd coefficient's parity flips by the same known bits.
  const bool finite =
      !isUnbounded(d.lo) && !isUnbounded(d.hi) && !isUnbounded(next.lo) && !isUnbounded(next.hi);
  const long stepLo = next.lo - d.lo, stepHi = next.hi - d.hi;
  const int before = knownParity(d), after = knownParity(next);
  const int parityFlip = (before >= 0 ? before : 0) ^ (after >= 0 ? after : 0);
  const int openStep = (after < 0) - (before < 0);
  for (const auto& [row, a] : rowsOf(v)) {
    RowState& s = rows_[static_cast<size_t>(row)];
    if (finite) {
      const __int128 wide = a;
      s.minFinite += wide * (a > 0 ? stepLo : stepHi);
      s.maxFinite += wide * (a > 0 ? stepHi : stepLo);
      if ((a & 1L) != 0) s.fixedOddParity ^= parityFlip, s.openOdd += openStep;
    } else {
      reaccount(row, a, d, next);
    }
    if (record && !s.queued) {
      s.queued = true;
      queue_.push_back(row);
    }
  }
  d = next;
}

bool Propagator::restrict(int v, long lo, long hi, int parity) {
  const Domain& d = domains_[static_cast<size_t>(v)];
  Domain next = d;
  if (parity >= 0) {
    if (d.parity >= 0 && d.parity != parity) return false;
    next.parity = parity;
  }
  next.lo = std::max(d.lo, lo), next.hi = std::min(d.hi, hi);
  std::tie(next.lo, next.hi) = withParity(next.lo, next.hi, next.parity);
  if (next.lo > next.hi) return false;
  if (next.lo == d.lo && next.hi == d.hi && next.parity == d.parity) return true;
  ++steps_;
  int& count = tightenings_[static_cast<size_t>(v)];
  if (count++ == 0) touched_.push_back(v);
  // The same domain tightened again and again in one propagation while still wider than any
  // real count: creeping.
  if (count > kCreep && next.hi - next.lo > kWide) creeping_ = true;
  apply(v, next, true);
  return true;
}

void Propagator::queueAll() {
  for (size_t r = 0; r < rows_.size(); ++r)
    if (!rows_[r].queued) rows_[r].queued = true, queue_.push_back(static_cast<int>(r));
}

bool Propagator::propagate() {
  const size_t limit = steps_ + stepLimit_;
  size_t visits = 0;
  stalled_ = false;
  conflictRow_ = -1;
  auto reset = [&] {
    for (int r : queue_) rows_[static_cast<size_t>(r)].queued = false;
    queue_.clear();
    for (int v : touched_) tightenings_[static_cast<size_t>(v)] = 0;
    touched_.clear();
    creeping_ = false;
  };
  while (!queue_.empty()) {
    const int row = queue_.back();
    queue_.pop_back();
    rows_[static_cast<size_t>(row)].queued = false;
    if (!propagateRow(row)) {
      conflictRow_ = row;
      reset();
      return false;
    }
    const bool late = limits_ && (++visits & 1023) == 0 && limits_->stop();
    if (steps_ > limit || creeping_ || late) {  // stopped short: proves nothing, harms nothing
      stalled_ = true;
      reset();
      return true;
    }
  }
  reset();
  return true;
}

bool Propagator::propagateRow(int row) {
  const SearchRow& r = p_.rows[static_cast<size_t>(row)];
  const RowState& s = rows_[static_cast<size_t>(row)];
  if (s.minInfinite == 0 && s.minFinite > r.hi) return false;
  if (s.maxInfinite == 0 && s.maxFinite < r.lo) return false;
  // A parity row's sum has its residue mod 2, and so has an equality's (its right-hand side):
  // after elimination a paved face's row is an equality with a helper of coefficient 2, where a
  // curve's own parity (a one-curve paved row) still decides the others' mod 2.
  const bool parityKnown = r.even || r.lo == r.hi;
  const int residue = r.even ? r.residue : static_cast<int>(r.lo & 1L);
  if (parityKnown && s.openOdd == 0) {
    // Only even-coefficient terms are open: the sum's parity is known.
    if (s.fixedOddParity != residue) return false;
  }
  // A side the row's whole range keeps already (its greatest sum at most hi, or its least at
  // least lo) tightens no term: a fifth of the terms a small part's dives visited.
  const bool upperUsable =
      r.hi < kOpenRow && s.minInfinite <= 1 && (s.maxInfinite > 0 || s.maxFinite > r.hi);
  const bool lowerUsable =
      r.lo > -kOpenRow && s.maxInfinite <= 1 && (s.minInfinite > 0 || s.minFinite < r.lo);
  if (upperUsable || lowerUsable) {
    // What the row's range leaves beyond its least (greatest) sum: a term whose own spread
    // |a| (hi - lo) fits in it cannot tighten on that side (its new bound would be lo +
    // floor(slack / a), no tighter than hi), decided without the division most terms skip.
    // Tightenings in this pass only shrink the slack: one it then misses, the row's next
    // visit (queued by that change) sees.
    const __int128 slackUp = static_cast<__int128>(r.hi) - s.minFinite;
    const __int128 slackLow = s.maxFinite - static_cast<__int128>(r.lo);
    // With every term finite (nearly every visit), one 64-bit filter first: the smaller usable
    // slack, held under 2^62 (a term it lets through is decided exactly below), against a unit
    // coefficient's width (assembly-60x4: 40 instructions a term, most of them two 128-bit
    // comparisons, for terms that nearly all pass).
    const bool finite = s.minInfinite == 0 && s.maxInfinite == 0;
    constexpr __int128 kHeld = __int128{1} << 62;
    const long filter =
        static_cast<long>(std::min(upperUsable ? std::min(slackUp, kHeld) : kHeld,
                                   lowerUsable ? std::min(slackLow, kHeld) : kHeld));
    for (const auto& [v, a] : r.terms) {
      const Domain& d = domains_[static_cast<size_t>(v)];
      if (finite && (a == 1 || a == -1) && d.hi - d.lo <= filter) continue;
      const long forMin = a > 0 ? d.lo : d.hi, forMax = a > 0 ? d.hi : d.lo;
      const __int128 spread = static_cast<__int128>(a > 0 ? a : -a) * (d.hi - d.lo);
      const bool up = upperUsable && (s.minInfinite == 0 ? spread > slackUp : isUnbounded(forMin));
      const bool low =
          lowerUsable && (s.maxInfinite == 0 ? spread > slackLow : isUnbounded(forMax));
      if (!up && !low) continue;
      long newLo = -kNoBound, newHi = kNoBound;
      // a x <= hi - (min of the others)
      if (up) {
        const __int128 others =
            s.minFinite - (isUnbounded(forMin) ? 0 : static_cast<__int128>(a) * forMin);
        const __int128 room = static_cast<__int128>(r.hi) - others;
        if (a > 0)
          newHi = floorBound(room, a);
        else
          newLo = ceilBound(room, a);
      }
      // a x >= lo - (max of the others)
      if (low) {
        const __int128 others =
            s.maxFinite - (isUnbounded(forMax) ? 0 : static_cast<__int128>(a) * forMax);
        const __int128 need = static_cast<__int128>(r.lo) - others;
        if (a > 0)
          newLo = std::max(newLo, ceilBound(need, a));
        else
          newHi = std::min(newHi, floorBound(need, a));
      }
      if ((newLo > d.lo || newHi < d.hi) && !restrict(v, newLo, newHi)) return false;
    }
  }
  if (parityKnown && s.openOdd == 1) {
    for (const auto& [v, a] : r.terms) {
      if (a % 2 == 0 || fixed(v) || parity(v) >= 0) continue;
      if (!restrict(v, -kNoBound, kNoBound, residue ^ s.fixedOddParity)) return false;
      break;
    }
  }
  return true;
}

void Propagator::undo(size_t mark) {
  while (trail_.size() > mark) {
    const Entry e = trail_.back();
    trail_.pop_back();
    apply(e.var, e.old, false);
  }
  for (int r : queue_) rows_[static_cast<size_t>(r)].queued = false;
  queue_.clear();
}

}  // namespace iastudio
