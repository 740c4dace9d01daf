#pragma once
// Private: a point of a part's continuous relaxation, for parts beyond lp_solve's reach. Every
// row's range and every domain hold (parities are dropped) and the point is the weighted
// least-squares one nearest each variable's best value, found by ADMM in the splitting of OSQP
// (Stellato, Banjac, Goulart, Bemporad and Boyd, 2020): one sparse Cholesky factorisation of
// P + sigma I + C^T R C (Eigen's LDL^T on smaller parts, CHOLMOD's on larger), then cheap
// iterations of a solve, a projection on the ranges and a dual step. It is approximate (a residual
// of about 1e-3 of a curve's interval), which is all its use needs: the dives of relaxation_dive.h
// search the integer points in a narrow box around it, and the largest ratio comes out near the
// relaxation's.
//
// Decided: the weights are those of least_squares_hints.h (1/goal^2 per goal, a tenth of that
// for goal-less variables); rho is 1 on inequality rows and domains and 1,000 on equalities, as
// OSQP sets it, and kept fixed, so one factorisation serves every cap of a bisection: a cap
// only moves the domains, never the matrix.

#include <chrono>
#include <memory>
#include <utility>
#include <vector>

#include "solve/search_limits.h"
#include "solve/search_problem.h"

namespace iastudio {

class RelaxationPoint {
 public:
  /// Factorises once (about 0.12 s for 7,000 variables, 0.5 s for 18,000 on 2 cores).
  explicit RelaxationPoint(const SearchProblem& problem);
  ~RelaxationPoint();
  RelaxationPoint(const RelaxationPoint&) = delete;
  RelaxationPoint& operator=(const RelaxationPoint&) = delete;

  /// Whether the factorisation succeeded (a definite matrix; it always is unless memory ran
  /// out or the data are beyond double precision).
  [[nodiscard]] bool ready() const;

  /// The relaxation's point with every goal's ratio at most `cap` (infinity: no cap), from where
  /// the last call ended (a warm start). Empty when the limits stopped it or its domains are
  /// empty under the cap.
  [[nodiscard]] std::vector<double> solve(double cap, const SearchLimits& limits);
  /// The same with each variable's domain narrowed to `domains` (one per variable: a level
  /// search's box); the matrix is the same, so one factorisation serves every box.
  [[nodiscard]] std::vector<double> solve(const std::vector<std::pair<long, long>>& domains,
                                          const SearchLimits& limits);

  /// A guess of the factorisation's seconds for a problem of this many variables (measured on
  /// the generated assemblies; fill grows faster than the size).
  [[nodiscard]] static double factorSeconds(size_t variables);
  /// Whether a factorisation of that many variables is worth starting with this much time left
  /// (four times its expected cost).
  [[nodiscard]] static bool worthFactorising(size_t variables, double secondsLeft);
  /// The entries of C^T C before fill, the sum of the squared row lengths: a paved face's parity
  /// row over thousands of curves alone makes millions, and the factorisation a dense block.
  [[nodiscard]] static size_t productEntries(const SearchProblem& problem);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iastudio
