#include "solve/lp_feasibility.h"

#include <cmath>

#include "solve/goal_ratios.h"
#include "solve/ilp.h"

namespace iastudio {

namespace {
double bound(long b) { return realDomainBound(b, kUnbounded); }
double rowBound(long b) { return realRowBound(b, kUnbounded); }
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
      const int q = m.addColumn(-kUnbounded, kUnbounded, true);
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
      const int k = m.addColumn(-kUnbounded, kUnbounded, true);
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
  IlpModel model = program(p, false);
  model.firstPoint = firstPoint;
  const IlpResult result = solveIlp(model, limits);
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
