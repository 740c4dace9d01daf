#include "solve/least_squares_hints.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

#include "solve/goal_ratios.h"

namespace iastudio {

namespace {
// Goal-less variables (slacks, helpers) move freely; fixed ones do not move.
constexpr double kFreeWeight = 1e-2;
constexpr double kFixedWeight = 1e6;
constexpr int kIterations = 2000;
constexpr int kIterationsPerCheck = 100;
constexpr int kRounds = 4;
}  // namespace

std::vector<long> leastSquaresHints(const SearchProblem& p, const SearchLimits& limits) {
  const Eigen::Index n = static_cast<Eigen::Index>(p.vars.size());
  Eigen::VectorXd target(n), inverseWeight(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const SearchVariable& v = p.vars[static_cast<size_t>(k)];
    target[k] = static_cast<double>(bestValue(v, v.lo, v.hi, v.parity));
    double w = 0;
    // A step of one interval weighs by the goal's size: a ratio, as the objective.
    for (const GoalMember& g : v.goals) w += 1 / std::max(g.goal * g.goal, 1e-6);
    if (v.goals.empty()) w = kFreeWeight;
    if (v.lo == v.hi) w = kFixedWeight;
    inverseWeight[k] = 1 / w;
  }
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> rhs;
  for (const SearchRow& r : p.rows) {
    if (r.even || r.lo != r.hi) continue;
    const int row = static_cast<int>(rhs.size());
    for (const auto& [k, a] : r.terms) entries.emplace_back(row, k, static_cast<double>(a));
    rhs.push_back(static_cast<double>(r.lo));
  }
  std::vector<long> hints(p.vars.size());
  for (size_t k = 0; k < hints.size(); ++k) hints[k] = std::lround(target[static_cast<long>(k)]);
  if (rhs.empty()) return hints;
  Eigen::SparseMatrix<double> E(static_cast<Eigen::Index>(rhs.size()), n);
  E.setFromTriplets(entries.begin(), entries.end());
  const Eigen::Map<const Eigen::VectorXd> c(rhs.data(), static_cast<Eigen::Index>(rhs.size()));
  Eigen::VectorXd x = target;
  // E W^-1 E^T lambda = c - E t; x = t + W^-1 E^T lambda. Variables the point puts beyond a
  // bound are held at it and the point is made again (a few rounds of an active set).
  for (int round = 0; round < kRounds; ++round) {
    if (limits.stop()) return {};
    const Eigen::SparseMatrix<double> scaled = E * inverseWeight.asDiagonal();
    Eigen::SparseMatrix<double> normal = scaled * E.transpose();
    // A touch of regularisation keeps the system definite where rows repeat one another.
    for (Eigen::Index i = 0; i < normal.rows(); ++i) normal.coeffRef(i, i) += 1e-9;
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-8);
    cg.compute(normal);
    if (limits.stop()) return {};  // the normal matrix and its preconditioner: 0.1-0.2 s on 47,000
    // In short runs, each resumed from the last, so the clock is looked at every few
    // milliseconds (a 47,000-variable part's solve ran 0.5 s past a 2 s limit in one piece).
    cg.setMaxIterations(kIterationsPerCheck);
    const Eigen::VectorXd b = c - E * target;
    Eigen::VectorXd lambda = Eigen::VectorXd::Zero(b.size());
    for (int done = 0; done < kIterations; done += kIterationsPerCheck) {
      if (limits.stop()) return {};
      lambda = cg.solveWithGuess(b, lambda);
      if (cg.info() == Eigen::Success) break;
    }
    x = target + inverseWeight.asDiagonal() * (E.transpose() * lambda);
    bool held = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      const SearchVariable& v = p.vars[static_cast<size_t>(k)];
      const double out = x[k] < static_cast<double>(v.lo) - 0.5   ? static_cast<double>(v.lo)
                         : x[k] > static_cast<double>(v.hi) + 0.5 ? static_cast<double>(v.hi)
                                                                  : NAN;
      if (std::isnan(out) || inverseWeight[k] == 1 / kFixedWeight) continue;
      target[k] = out, inverseWeight[k] = 1 / kFixedWeight, held = true;
    }
    if (!held) break;
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    const SearchVariable& v = p.vars[static_cast<size_t>(k)];
    const double lo = isUnbounded(v.lo) ? -1e15 : static_cast<double>(v.lo);
    const double hi = isUnbounded(v.hi) ? 1e15 : static_cast<double>(v.hi);
    hints[static_cast<size_t>(k)] = std::lround(std::clamp(x[k], lo, hi));
  }
  return hints;
}

}  // namespace iastudio
