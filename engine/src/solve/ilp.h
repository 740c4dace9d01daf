#pragma once
// Private: a small mixed-integer linear program and its solution by lp_solve. The only file that
// includes lp_solve's header is ilp.cpp (it defines TRUE, FALSE, EQ, ... as macros).

#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "solve/search_limits.h"

namespace iastudio {

constexpr double kUnbounded = std::numeric_limits<double>::infinity();

struct IlpRow {
  std::vector<std::pair<int, double>> terms;  ///< (0-based column, coefficient)
  double lo = -kUnbounded, hi = kUnbounded;   ///< lo <= sum <= hi
};

struct IlpModel {
  std::vector<double> lo, hi;  ///< per column
  std::vector<bool> integer;   ///< per column
  std::vector<IlpRow> rows;
  std::vector<std::pair<int, double>> objective;  ///< minimised; empty: any feasible point
  int addColumn(double lo, double hi, bool isInteger) {
    this->lo.push_back(lo);
    this->hi.push_back(hi);
    integer.push_back(isInteger);
    return static_cast<int>(this->lo.size()) - 1;
  }
};

enum class IlpStatus { Optimal, Infeasible, TimeLimit, Error };

struct IlpResult {
  IlpStatus status = IlpStatus::Error;
  std::vector<double> x;
  double objective = 0;
};

/// Solves on a fresh lp_solve model each time (re-solving one model misreports,
/// docs/platform.md). The limits' deadline and interrupt stop it through lp_solve's abort
/// callback (its own timeout is in whole seconds); stopped, it reports TimeLimit.
[[nodiscard]] IlpResult solveIlp(const IlpModel& model, const SearchLimits& limits);

/// The continuous relaxation of one model (its integer marks ignored), re-solved under changing
/// column bounds from its last basis: what a branch and bound of its own needs
/// (strong_branching.h). A warm INFEASIBLE is confirmed from lp_solve's default basis before it
/// is believed (warm re-solves of integer models misreported it, docs/platform.md).
class WarmRelaxation {
 public:
  WarmRelaxation(const IlpModel& model, const SearchLimits& limits);
  ~WarmRelaxation();
  WarmRelaxation(const WarmRelaxation&) = delete;
  WarmRelaxation& operator=(const WarmRelaxation&) = delete;

  enum class Outcome { Solved, Infeasible, Stopped };
  /// Solves within column bounds `lo` and `hi` (finite or +-kUnbounded, lo <= hi); Solved
  /// fills `x`. Stopped: the limits ran out or lp_solve gave no answer it stands by.
  Outcome solve(const std::vector<double>& lo, const std::vector<double>& hi,
                std::vector<double>& x);
  long solves() const { return solves_; }

 private:
  struct Model;
  std::unique_ptr<Model> model_;
  long solves_ = 0;
};

}  // namespace iastudio
