#include "solve/lp_feasibility.h"

#include <cmath>

#include "solve/goal_ratios.h"
#include "solve/ilp.h"
#include "solve/strong_branching.h"

namespace iastudio {

namespace {
double bound(long b) { return realDomainBound(b, kUnbounded); }
double rowBound(long b) { return realRowBound(b, kUnbounded); }
/// The range of k where sum = 2 k + residue and sum lies on this side of `end` (infinite stays).
double halfRange(double end, long residue, bool upper) {
  if (std::isinf(end)) return end;
  const double k = (end - static_cast<double>(residue)) / 2;
  return upper ? std::floor(k) : std::ceil(k);
}
}  // namespace

namespace {

/// The component as lp_solve's program: the variables (integer unless `relaxed`), per goal a
/// deviation |x - best| weighted by 1/goal, the rows; parity as sum - 2k = residue (omitted
/// when relaxed).
IlpModel program(const SearchProblem& p, bool relaxed) {
  IlpModel m;
  for (const SearchVariable& v : p.vars) {
    auto [lo, hi] = withParity(v.lo, v.hi, v.parity);
    m.addColumn(bound(lo), bound(hi), !relaxed);
  }
  for (size_t k = 0; k < p.vars.size(); ++k) {
    const SearchVariable& v = p.vars[k];
    if (v.parity >= 0 && !relaxed) {  // x = 2 q + parity
      const auto [lo, hi] = withParity(v.lo, v.hi, v.parity);
      const int q = m.addColumn(halfRange(bound(lo), v.parity, false),
                                halfRange(bound(hi), v.parity, true), true);
      m.rows.push_back({{{static_cast<int>(k), 1}, {q, -2}},
                        static_cast<double>(v.parity),
                        static_cast<double>(v.parity)});
    }
    // |x - best| <= d, d weighted by 1/goal per goal (a class's goals add up).
    double weight = 0;
    for (const GoalMember& g : v.goals) weight += 1 / std::max(g.goal, 1e-3);
    if (weight == 0) continue;
    const long best = bestValue(v, v.lo, v.hi, v.parity);
    const int d = m.addColumn(0, kUnbounded, false);
    m.rows.push_back({{{d, 1}, {static_cast<int>(k), -1}}, -static_cast<double>(best), kUnbounded});
    m.rows.push_back({{{d, 1}, {static_cast<int>(k), 1}}, static_cast<double>(best), kUnbounded});
    m.objective.push_back({d, weight});
  }
  for (const SearchRow& r : p.rows) {
    IlpRow row;
    for (const auto& [k, a] : r.terms) row.terms.push_back({k, static_cast<double>(a)});
    if (r.even && !relaxed) {  // sum - 2 k = residue, the range on the sum
      // k's bounds from the sum's, where the terms' are finite: a tighter relaxation, and
      // strong branching on a bounded k needs no cold start (ilp.h's WarmRelaxation).
      double least = 0, most = 0;
      for (const auto& [k, a] : r.terms) {
        const auto [lo, hi] =
            withParity(p.vars[static_cast<size_t>(k)].lo, p.vars[static_cast<size_t>(k)].hi,
                       p.vars[static_cast<size_t>(k)].parity);
        least += a > 0 ? a * bound(lo) : a * bound(hi);
        most += a > 0 ? a * bound(hi) : a * bound(lo);
      }
      least = std::max(least, rowBound(r.lo)), most = std::min(most, rowBound(r.hi));
      const int k =
          m.addColumn(halfRange(least, r.residue, false), halfRange(most, r.residue, true), true);
      IlpRow parity = row;
      parity.terms.push_back({k, -2});
      parity.lo = parity.hi = r.residue;
      m.rows.push_back(parity);
    }
    row.lo = rowBound(r.lo), row.hi = rowBound(r.hi);
    if (!std::isinf(row.lo) || !std::isinf(row.hi)) m.rows.push_back(row);
  }
  return m;
}

}  // namespace

LpRelaxation lpRelaxation(const SearchProblem& p, const SearchLimits& limits) {
  const IlpResult result = solveIlp(program(p, true), limits);
  LpRelaxation out;
  out.infeasible = result.status == IlpStatus::Infeasible;
  if (result.status != IlpStatus::Optimal) return out;
  for (size_t k = 0; k < p.vars.size(); ++k) out.hints.push_back(std::lround(result.x[k]));
  return out;
}

LpPoint lpSolvePoint(const SearchProblem& p, const SearchLimits& limits, bool firstPoint) {
  const IlpModel model = program(p, false);
  // A question ("is there a point in this box?") by our strong branching, which proves "none"
  // where lp_solve's own branch and bound does not (strong_branching.h).
  const IlpResult result =
      firstPoint ? strongBranchingPoint(model, limits) : solveIlp(model, limits);
  LpPoint point;
  if (result.status == IlpStatus::Infeasible) point.provedInfeasible = true;
  if (!result.x.empty()) {
    std::vector<long> x(p.vars.size());
    for (size_t k = 0; k < x.size(); ++k) x[k] = std::lround(result.x[k]);
    if (satisfies(p, x)) point.x = std::move(x);
  }
  return point;
}

}  // namespace iastudio
