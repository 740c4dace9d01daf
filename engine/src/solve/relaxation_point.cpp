#include "solve/relaxation_point.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include "solve/goal_ratios.h"

namespace iastudio {

namespace {
constexpr double kInfinite = 1e30;
constexpr double kRho = 1, kEqualityRho = 1e3, kOpenRho = 1e-6, kSigma = 1e-6, kAlpha = 1.6;
constexpr double kFreeWeight = 1e-4;
constexpr int kIterations = 300;
constexpr int kCheckEvery = 25;
constexpr double kPrimalTolerance = 5e-3, kDualTolerance = 5e-2;
// The factorisation is made only with this many times its expected cost left.
constexpr double kFactorRoom = 4;
// From this size on, CHOLMOD factorises (METIS's ordering, supernodal where the fill is high)
// in place of Eigen's simplicial LDL^T with AMD: 17,800 variables (assembly-500x10's part)
// 0.45 s instead of 3.2 s, 21,269 0.70 s instead of 6.2 s, 6,821 0.12 s instead of 0.20; on
// 2,386 METIS's ordering alone costs more than Eigen's whole factorisation (0.045 s, 0.016).
constexpr Eigen::Index kCholmodVariables = 4000;
std::mutex metisOrdering;

// Finite stand-ins for infinity: the projection on a range clamps to them.
double rowSide(long b) { return realRowBound(b, kInfinite); }
double domainSide(long b) { return realDomainBound(b, kInfinite); }
}  // namespace

struct RelaxationPoint::Impl {
  const SearchProblem& p;
  Eigen::Index n = 0, rows = 0, m = 0;  // variables, problem rows, rows with the domains
  Eigen::SparseMatrix<double> C;        // the rows, then one identity row per variable
  Eigen::VectorXd lo, hi;               // C's ranges without a cap
  Eigen::VectorXd weight, q, rho;
  // One of the two, by size (kCholmodVariables).
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> simplicial;
  std::unique_ptr<Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>>> cholmod;
  Eigen::VectorXd x, z, y;  // the iterate, kept for a warm start
  bool ready = false;

  explicit Impl(const SearchProblem& problem) : p(problem) {
    n = static_cast<Eigen::Index>(p.vars.size());
    rows = static_cast<Eigen::Index>(p.rows.size());
    m = rows + n;
    std::vector<Eigen::Triplet<double>> entries;
    lo.resize(m), hi.resize(m), rho.resize(m);
    for (Eigen::Index r = 0; r < rows; ++r) {
      const SearchRow& row = p.rows[static_cast<size_t>(r)];
      for (const auto& [k, a] : row.terms) entries.emplace_back(r, k, static_cast<double>(a));
      lo[r] = rowSide(row.lo), hi[r] = rowSide(row.hi);
    }
    weight.resize(n), q.resize(n), x.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const SearchVariable& v = p.vars[static_cast<size_t>(k)];
      entries.emplace_back(rows + k, k, 1.0);
      lo[rows + k] = domainSide(v.lo), hi[rows + k] = domainSide(v.hi);
      double w = 0;
      // A step of one interval weighs by the goal's size: a ratio, as the objective.
      for (const GoalMember& g : v.goals) w += 1 / std::max(g.goal * g.goal, 1e-6);
      weight[k] = v.goals.empty() ? kFreeWeight : w;
      const double best = static_cast<double>(bestValue(v, v.lo, v.hi, v.parity));
      q[k] = -weight[k] * best;
      x[k] = best;
    }
    // As OSQP: equalities stiff, a row open on both sides (a free variable's domain) all but
    // left out.
    for (Eigen::Index i = 0; i < m; ++i)
      rho[i] = lo[i] == hi[i]                              ? kEqualityRho
               : lo[i] <= -kInfinite && hi[i] >= kInfinite ? kOpenRho
                                                           : kRho;
    C.resize(m, n);
    C.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseMatrix<double> K = C.transpose() * rho.asDiagonal() * C;
    for (Eigen::Index k = 0; k < n; ++k) K.coeffRef(k, k) += weight[k] + kSigma;
    if (n < kCholmodVariables) {
      simplicial.compute(K);
      ready = simplicial.info() == Eigen::Success;
    } else {
      cholmod = std::make_unique<Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>>>();
      cholmod->setMode(Eigen::CholmodAuto);  // CHOLMOD's choice: supernodal where fill is high
      cholmod_common& common = cholmod->cholmod();
      common.nmethods = 1, common.method[0].ordering = CHOLMOD_METIS;
      common.print = 0;  // no message of its own on stdout: ready says whether it worked
      // METIS keeps its random generator's state in a global: parts solved on other threads
      // order their matrices one at a time.
      const std::lock_guard<std::mutex> lock(metisOrdering);
      cholmod->compute(K);
      ready = cholmod->info() == Eigen::Success;
    }
    z = (C * x).cwiseMax(lo).cwiseMin(hi);
    y = Eigen::VectorXd::Zero(m);
  }

  std::vector<double> solve(double cap, const SearchLimits& limits) {
    if (!ready) return {};
    Eigen::VectorXd l = lo, u = hi;
    if (std::isfinite(cap))
      for (Eigen::Index k = 0; k < n; ++k) {
        const SearchVariable& v = p.vars[static_cast<size_t>(k)];
        if (v.goals.empty()) continue;
        const auto [clo, chi] = valuesUnderCap(v, cap);
        if (!narrow(l, u, k, clo, chi)) return {};
      }
    return iterate(l, u, limits);
  }

  std::vector<double> solve(const std::vector<std::pair<long, long>>& domains,
                            const SearchLimits& limits) {
    if (!ready || domains.size() != static_cast<size_t>(n)) return {};
    Eigen::VectorXd l = lo, u = hi;
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto [dlo, dhi] = domains[static_cast<size_t>(k)];
      if (!narrow(l, u, k, dlo, dhi)) return {};
    }
    return iterate(l, u, limits);
  }

  /// Variable k's domain row narrowed to [dlo, dhi]; false when that leaves it empty.
  bool narrow(Eigen::VectorXd& l, Eigen::VectorXd& u, Eigen::Index k, long dlo, long dhi) const {
    l[rows + k] = std::max(l[rows + k], domainSide(dlo));
    u[rows + k] = std::min(u[rows + k], domainSide(dhi));
    return l[rows + k] <= u[rows + k];
  }

  /// ADMM from the kept iterate with the rows' and domains' ranges [l, u].
  std::vector<double> iterate(const Eigen::VectorXd& l, const Eigen::VectorXd& u,
                              const SearchLimits& limits) {
    for (int it = 1; it <= kIterations; ++it) {
      const Eigen::VectorXd rhs = kSigma * x - q + C.transpose() * (rho.cwiseProduct(z) - y).eval();
      const Eigen::VectorXd xt =
          cholmod ? cholmod->solve(rhs).eval() : simplicial.solve(rhs).eval();
      const Eigen::VectorXd zt = C * xt;
      const Eigen::VectorXd relaxed = kAlpha * zt + (1 - kAlpha) * z;
      const Eigen::VectorXd zn = (relaxed + y.cwiseQuotient(rho)).cwiseMax(l).cwiseMin(u);
      y += rho.cwiseProduct(relaxed - zn);
      x = kAlpha * xt + (1 - kAlpha) * x;
      z = zn;
      if (it % kCheckEvery != 0) continue;
      if (limits.stop()) return {};
      const double primal = (C * x - z).lpNorm<Eigen::Infinity>();
      const double dual =
          (weight.cwiseProduct(x) + q + C.transpose() * y).lpNorm<Eigen::Infinity>();
      if (!std::isfinite(primal) || !std::isfinite(dual)) return {};  // beyond double precision
      if (primal < kPrimalTolerance && dual < kDualTolerance) break;
    }
    if (!x.allFinite()) return {};
    return std::vector<double>(x.data(), x.data() + n);
  }
};

RelaxationPoint::RelaxationPoint(const SearchProblem& problem)
    : impl_(std::make_unique<Impl>(problem)) {}
RelaxationPoint::~RelaxationPoint() = default;

bool RelaxationPoint::ready() const { return impl_->ready; }

std::vector<double> RelaxationPoint::solve(double cap, const SearchLimits& limits) {
  return impl_->solve(cap, limits);
}

std::vector<double> RelaxationPoint::solve(const std::vector<std::pair<long, long>>& domains,
                                           const SearchLimits& limits) {
  return impl_->solve(domains, limits);
}

size_t RelaxationPoint::productEntries(const SearchProblem& problem) {
  size_t out = 0;
  for (const SearchRow& r : problem.rows) out += r.terms.size() * r.terms.size();
  return out;
}

bool RelaxationPoint::worthFactorising(size_t variables, double secondsLeft) {
  return secondsLeft > kFactorRoom * factorSeconds(variables);
}

double RelaxationPoint::factorSeconds(size_t variables) {
  // 0.12 s at 6,821 variables, 0.45 at 17,800, 0.70 at 21,269, 2.5 at 46,897, 4.2 at 54,831
  // (the parts of assembly-250x8, 500x10, free-500x10, 800x16 and free-800x16; 0.013 s at
  // 2,386 with Eigen's own).
  return 0.12 * std::pow(static_cast<double>(variables) / 6821.0, 1.7);
}

}  // namespace iastudio
