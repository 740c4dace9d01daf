#include "solve/parity_lift.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <tuple>

#include "solve/domain_propagation.h"
#include "solve/equality_elimination.h"
#include "solve/goal_ratios.h"
#include "solve/sorted_terms.h"

namespace iastudio {

namespace {

// Equalities this long stay unpivoted (then kept mod 2 as they are: still a necessary condition).
constexpr size_t kLongestParityPivotRow = 64;

// Fresh starts of the residue choices after a variable is left with neither parity.
constexpr int kRestarts = 50;

// Domains this wide count as unbounded when pivots are chosen.
constexpr int kRoomy = 16;

bool openRow(long b) { return b <= -kOpenRow || b >= kOpenRow; }
int bit(__int128 v) { return static_cast<int>(v & 1); }  // two's complement: -1 is odd

/// out = a xor b, both sorted.
void symmetricDifference(const std::vector<int>& a, const std::vector<int>& b,
                         std::vector<int>& out) {
  out.clear();
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
}

/// Solves the equations over GF(2) in place by sparse elimination to reduced row echelon form
/// (each pivot then in its own equation only, beside free variables), pivoting on the variable
/// with the most room (its residue is the one that may differ from the reference's), then in
/// fewest equations to keep fill low. Sets the pivot of each equation (-1: none, the equation
/// emptied); Contradiction when an equation reduces to 0 = 1. Stops at the time limit (on
/// assembly-500x10's 17,800 classes it takes 0.07 s).
enum class Elimination { Done, Contradiction, Stopped };
Elimination eliminate(std::vector<ParityEquation>& eqs, const std::vector<int>& room,
                      std::vector<int>& pivotOf, const SearchLimits* limits) {
  const size_t variables = room.size();
  std::vector<std::vector<int>> eqsOf(variables);  // may hold equations a variable has left
  std::vector<size_t> uses(variables, 0);
  for (size_t e = 0; e < eqs.size(); ++e)
    for (int v : eqs[e].vars) {
      eqsOf[static_cast<size_t>(v)].push_back(static_cast<int>(e));
      ++uses[static_cast<size_t>(v)];
    }
  std::vector<int> order(eqs.size());
  for (size_t e = 0; e < eqs.size(); ++e) order[e] = static_cast<int>(e);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return eqs[static_cast<size_t>(a)].vars.size() < eqs[static_cast<size_t>(b)].vars.size();
  });
  pivotOf.assign(eqs.size(), -1);
  std::vector<int> scratch;
  size_t done = 0;
  for (int e : order) {
    if (limits && (++done & 255) == 0 && limits->stop()) return Elimination::Stopped;
    const ParityEquation& pivotEq = eqs[static_cast<size_t>(e)];
    if (pivotEq.vars.empty()) {
      if (pivotEq.rhs) return Elimination::Contradiction;
      continue;
    }
    int pivot = pivotEq.vars.front();
    for (int v : pivotEq.vars) {
      const size_t a = static_cast<size_t>(v), b = static_cast<size_t>(pivot);
      if (room[a] > room[b] || (room[a] == room[b] && uses[a] < uses[b])) pivot = v;
    }
    pivotOf[static_cast<size_t>(e)] = pivot;
    std::vector<int> others = std::move(eqsOf[static_cast<size_t>(pivot)]);
    std::sort(others.begin(), others.end());
    others.erase(std::unique(others.begin(), others.end()), others.end());
    for (int o : others) {
      if (o == e) continue;
      ParityEquation& eq = eqs[static_cast<size_t>(o)];
      if (!std::binary_search(eq.vars.begin(), eq.vars.end(), pivot)) continue;
      for (int v : pivotEq.vars) {
        if (std::binary_search(eq.vars.begin(), eq.vars.end(), v)) {
          --uses[static_cast<size_t>(v)];
        } else {
          ++uses[static_cast<size_t>(v)];
          eqsOf[static_cast<size_t>(v)].push_back(o);
        }
      }
      symmetricDifference(eq.vars, pivotEq.vars, scratch);
      eq.vars.swap(scratch);
      eq.rhs ^= pivotEq.rhs;
    }
    eqsOf[static_cast<size_t>(pivot)] = {e};
    uses[static_cast<size_t>(pivot)] = 1;
  }
  return Elimination::Done;
}

}  // namespace

std::vector<ParityEquation> parityEquations(const SearchProblem& p) {
  std::vector<ParityEquation> out;
  auto add = [&](const Terms& terms, int rhs) {
    ParityEquation eq;
    eq.rhs = rhs;
    for (const auto& [k, a] : terms)
      if (bit(a)) eq.vars.push_back(k);
    std::sort(eq.vars.begin(), eq.vars.end());
    out.push_back(std::move(eq));
  };
  SearchProblem equalities;
  equalities.vars = p.vars;
  for (const SearchRow& r : p.rows) {
    if (r.even) add(r.terms, r.residue & 1);
    if (!openRow(r.lo) && r.lo == r.hi) {
      SearchRow e = r;
      e.even = false;
      equalities.rows.push_back(std::move(e));
    }
  }
  const Eliminated reduced = eliminateEqualities(equalities, false, kLongestParityPivotRow);
  if (reduced.infeasible) {
    out.push_back({{}, 1});  // 0 = 1: the equalities have no integer point
    return out;
  }
  for (const SearchRow& r : reduced.problem.rows)
    if (!openRow(r.lo) && r.lo == r.hi) add(r.terms, bit(r.lo));
  return out;
}

ParityLift liftParities(const SearchProblem& p, const std::vector<ParityEquation>& equations,
                        const std::vector<long>& reference, double cap,
                        const SearchProblem* propagated, const SearchLimits* limits) {
  ParityLift out;
  const size_t n = p.vars.size();
  // Each domain under the cap and the variable's parity; a one-value domain fixes the residue.
  std::vector<long> lo(n), hi(n);
  std::vector<int> known(n, -1);
  for (size_t j = 0; j < n; ++j) {
    const SearchVariable& v = p.vars[j];
    lo[j] = v.lo, hi[j] = v.hi;
    if (!std::isinf(cap) && !v.goals.empty()) {
      const auto [a, b] = valuesUnderCap(v, cap);
      lo[j] = std::max(lo[j], a), hi[j] = std::min(hi[j], b);
    }
    std::tie(lo[j], hi[j]) = withParity(lo[j], hi[j], v.parity);
    if (lo[j] > hi[j]) {
      out.contradiction = true;
      return out;
    }
  }
  // The domains the rows imply: a curve that fixed ones pin to 1 must stay odd.
  // Propagation is a relaxation: a contradiction here is a proof, as one mod 2 is.
  Propagator propagator(propagated ? *propagated : p);
  // Its propagations stop short at the time limit (missing a contradiction, never making one):
  // on assembly-500x10's 17,800 classes the lift ran 0.17 s past a part's share of 0.03 s.
  if (limits) propagator.watch(*limits);
  for (size_t j = 0; j < n; ++j)
    if (!propagator.restrict(static_cast<int>(j), lo[j], hi[j], p.vars[j].parity)) {
      out.contradiction = true;
      return out;
    }
  propagator.queueAll();
  if (!propagator.propagate()) {
    out.contradiction = true;
    return out;
  }
  std::vector<int> room(n);
  for (size_t j = 0; j < n; ++j) {
    const int v = static_cast<int>(j);
    lo[j] = propagator.lo(v), hi[j] = propagator.hi(v);
    if (propagator.parity(v) >= 0) known[j] = propagator.parity(v);
    if (lo[j] == hi[j]) known[j] = bit(lo[j]);
    room[j] = isUnbounded(lo[j]) || isUnbounded(hi[j])
                  ? kRoomy
                  : static_cast<int>(std::min<long>(hi[j] - lo[j], kRoomy));
  }
  // The equations over the variables whose residue is not known.
  std::vector<ParityEquation> eqs = equations;
  for (ParityEquation& eq : eqs) {
    std::vector<int> vars;
    for (int v : eq.vars) {
      if (known[static_cast<size_t>(v)] >= 0)
        eq.rhs ^= known[static_cast<size_t>(v)];
      else
        vars.push_back(v);
    }
    eq.vars.swap(vars);
  }
  std::vector<int> pivotOf;
  switch (eliminate(eqs, room, pivotOf, limits)) {
    case Elimination::Contradiction:
      out.contradiction = true;
      return out;
    case Elimination::Stopped:
      out.empty = true;  // no residue in time
      return out;
    case Elimination::Done:
      break;
  }
  // Free variables one at a time, tightest first, each at the reference's parity where the rows
  // let it be (propagated with the parity as part of its domain; else the other parity), each
  // pivot as soon as its equation's free variables all have theirs. Without propagation the
  // free choices alone break small sums: x_a = x_b + x_c with x_a <= 3 has no point with all
  // three even, which every equation mod 2 allows.
  out.residue.assign(n, -1);
  std::vector<std::vector<int>> eqsOf(n);
  std::vector<size_t> open(eqs.size(), 0);
  std::vector<char> isPivot(n, 0);
  for (size_t e = 0; e < eqs.size(); ++e) {
    const int pivot = pivotOf[e];
    if (pivot < 0) continue;
    isPivot[static_cast<size_t>(pivot)] = 1;
    for (int v : eqs[e].vars)
      if (v != pivot) eqsOf[static_cast<size_t>(v)].push_back(static_cast<int>(e)), ++open[e];
  }
  // Sets v's residue and every pivot it completes; false (state partly changed: undo) on a
  // contradiction.
  std::vector<std::pair<int, size_t>> opened;  // (equation, count before) to undo
  auto assign = [&](int v, int value) {
    std::vector<std::pair<int, int>> pending{{v, value}};
    while (!pending.empty()) {
      const auto [u, r] = pending.back();
      pending.pop_back();
      out.residue[static_cast<size_t>(u)] = r;
      if (!propagator.restrict(u, lo[static_cast<size_t>(u)], hi[static_cast<size_t>(u)], r) ||
          !propagator.propagate())
        return false;
      for (int e : eqsOf[static_cast<size_t>(u)]) {
        opened.push_back({e, open[static_cast<size_t>(e)]});
        if (--open[static_cast<size_t>(e)] > 0) continue;
        const int pivot = pivotOf[static_cast<size_t>(e)];
        int parity = eqs[static_cast<size_t>(e)].rhs;
        for (int w : eqs[static_cast<size_t>(e)].vars)
          if (w != pivot) parity ^= out.residue[static_cast<size_t>(w)];
        pending.push_back({pivot, parity});
      }
    }
    return true;
  };
  auto undo = [&](size_t mark, size_t openedMark) {
    propagator.undo(mark);
    for (; opened.size() > openedMark; opened.pop_back())
      open[static_cast<size_t>(opened.back().first)] = opened.back().second;
  };
  // Pivots of equations with no free variable: forced, so a contradiction is a proof.
  for (size_t e = 0; e < eqs.size(); ++e)
    if (pivotOf[e] >= 0 && open[e] == 0 && !assign(pivotOf[e], eqs[e].rhs)) {
      out.contradiction = true;
      return out;
    }
  // Where a variable has neither parity left, the choices start again with it first (and the
  // others that failed before it), a few times: the conflict is often a small sum of curves
  // whose parities have to be chosen together.
  std::vector<int> order;
  for (size_t j = 0; j < n; ++j)
    if (!isPivot[j]) order.push_back(static_cast<int>(j));
  std::vector<int> failures(n, 0);
  const size_t rootMark = propagator.mark(), rootOpened = opened.size();
  for (int restart = 0;; ++restart) {
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const size_t i = static_cast<size_t>(a), j = static_cast<size_t>(b);
      return failures[i] != failures[j] ? failures[i] > failures[j] : room[i] < room[j];
    });
    int failed = -1;
    size_t chosen = 0;
    for (int v : order) {
      if (limits && (++chosen & 63) == 0 && limits->stop()) {
        out.empty = true;  // no residue in time
        return out;
      }
      const size_t j = static_cast<size_t>(v);
      const long l = propagator.lo(v), h = propagator.hi(v);
      const int preferred = propagator.parity(v) >= 0 ? propagator.parity(v)
                            : l == h                  ? bit(l)
                                                      : bit(std::clamp(reference[j], l, h));
      const size_t mark = propagator.mark(), openedMark = opened.size();
      if (assign(v, preferred)) continue;
      undo(mark, openedMark);
      if (assign(v, 1 - preferred)) continue;
      failed = v;
      break;
    }
    if (failed < 0) break;
    if (restart == kRestarts || (limits && limits->stop())) {
      out.empty = true;  // no residue found by these orders of choices
      return out;
    }
    ++failures[static_cast<size_t>(failed)];
    undo(rootMark, rootOpened);
  }
  // The coarse problem over y.
  out.coarse.vars.resize(n);
  for (size_t j = 0; j < n; ++j) {
    const SearchVariable& v = p.vars[j];
    SearchVariable& c = out.coarse.vars[j];
    const int r = out.residue[j];
    c.lo = isUnbounded(lo[j]) ? lo[j] : static_cast<long>(ceilDiv(lo[j] - r, 2));
    c.hi = isUnbounded(hi[j]) ? hi[j] : static_cast<long>(floorDiv(hi[j] - r, 2));
    if (c.lo > c.hi) out.empty = true;
    for (const GoalMember& m : v.goals)
      c.goals.push_back(
          {m.goal / 2, m.scale, static_cast<long>(ceilDiv(m.scale * r + m.offset, 2))});
  }
  for (const SearchRow& r : p.rows) {
    SearchRow c;
    c.terms = r.terms;
    __int128 s = 0;
    for (const auto& [k, a] : r.terms)
      s += static_cast<__int128>(a) * out.residue[static_cast<size_t>(k)];
    c.lo = openRow(r.lo) ? r.lo : static_cast<long>(ceilDiv(r.lo - s, 2));
    c.hi = openRow(r.hi) ? r.hi : static_cast<long>(floorDiv(r.hi - s, 2));
    if (c.lo > c.hi) out.empty = true;
    out.coarse.rows.push_back(std::move(c));
  }
  return out;
}

std::vector<long> liftedPoint(const ParityLift& lift, const std::vector<long>& y) {
  std::vector<long> x(lift.residue.size());
  for (size_t j = 0; j < x.size(); ++j) x[j] = lift.residue[j] + 2 * y[j];
  return x;
}

std::vector<long> coarsePoint(const ParityLift& lift, const std::vector<long>& x) {
  std::vector<long> y(lift.residue.size());
  for (size_t j = 0; j < y.size(); ++j)
    y[j] = static_cast<long>(floorDiv(static_cast<__int128>(x[j]) - lift.residue[j], 2));
  return y;
}

}  // namespace iastudio
