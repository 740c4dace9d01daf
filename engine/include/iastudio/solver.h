#pragma once
// The interval-assignment solver: integers x that satisfy every row and bound and whose sorted
// ratio vector (ratio.h: f = x/g above the goal, g/x below) is lexicographically smallest,
// honest about what it proved.
//
// Method (engine/src/solve/, docs/solver.md has the details and the decisions):
//  1. Presolve (presolve.h): fixed variables substituted; one-variable rows to bounds and parity;
//     equalities of two variables (mapped faces) merged into equality classes that carry all
//     their goals; slacks absorbed into ranges and parity rows; duplicate and satisfied rows
//     dropped. Exact: the same integer points, mapped.
//  2. Components by the rows left, each with a share of the time by its size, solved in parallel
//     (component_solver.h): every variable alone; the ideal point; the exact T-join for parity
//     rows (parity_join.h); exact lexicographic branch and bound for small components; for the
//     rest a first point (a propagating dive, else lp_solve), neighbourhood search toward the
//     optimum, a proved lower bound on the largest ratio and, where it fits, the exact search
//     again to prove the optimum.
//  3. The answer is checked against every row and bound of the problem before it is returned;
//     a component's status says whether it was proved optimal, only found, proved infeasible, or
//     not solved in time. Infeasible parts are explained by an irreducible set of rows and bounds.
//  With a SolveCache, components an edit did not touch reuse their proved optimum. lp_solve stays
//  inside ilp.cpp, LEMON inside parity_join.cpp.

#include <atomic>
#include <string>
#include <vector>

#include "iastudio/problem.h"
#include "iastudio/solve_cache.h"

namespace iastudio {

enum class SolveStatus {
  Optimal,           ///< every component proved lexicographically optimal
  Feasible,          ///< a checked point; some component not proved optimal
  Infeasible,        ///< proved: no integer point (see the conflict)
  NoSolutionInTime,  ///< some component found no point within the time (named in explanation)
  Error,             ///< the problem is outside what the solver accepts (see explanation)
};
/// "optimal", "feasible-not-proved-optimal", "infeasible", "no-solution-in-time", "error".
[[nodiscard]] std::string solveStatusName(SolveStatus status);

struct SolveOptions {
  /// Wall-clock limit for the whole solve (presolve, every component, explanations).
  double timeLimitSeconds = 60;
  int threads = 2;
  SolveCache* cache = nullptr;  ///< optional: reuse and keep optimal components (thread-safe)
  bool parityJoin = true;  ///< parity-only components as T-joins; false: the general method only
  /// Set from another thread to stop the solve early: what has a point keeps it (as Feasible).
  const std::atomic<bool>* interrupt = nullptr;
};

/// One independent part of the problem after presolve.
struct ComponentReport {
  int variables = 0;  ///< problem columns in it
  int rows = 0;       ///< problem rows in it
  int classes = 0;    ///< its variables after presolve (equality classes)
  int rowsLeft = 0;   ///< its rows after presolve
  SolveStatus status = SolveStatus::Error;
  double seconds = 0;
  double maxF = 1;              ///< largest ratio of its answer (1 without goals or answer)
  double provedLowerBound = 1;  ///< every point has its largest ratio at least this
  std::string method;           ///< "parity join", "exact search", "dive + neighbourhoods", ...
  bool reused = false;          ///< taken from the cache
  std::string name;             ///< "x3, x7, ... (5 variables)", the columns it holds
};

/// Sizes before and after presolve.
struct PresolveReport {
  size_t variables = 0, rows = 0, classes = 0, rowsLeft = 0;
  size_t merged = 0, fixed = 0, slacks = 0, rowsToBounds = 0, duplicateRows = 0, satisfiedRows = 0;
  size_t capped = 0;  ///< goal-less variables bounded where larger values only help their rows
  [[nodiscard]] std::string text() const;  ///< one line
};

struct SolveResult {
  SolveStatus status = SolveStatus::Error;
  std::vector<long> x;         ///< one value per variable; empty without a checked point
  std::vector<double> ratios;  ///< sorted decreasing
  double seconds = 0;
  double provedLowerBound = 1;  ///< on the largest ratio, over the whole problem
  bool interrupted = false;     ///< SolveOptions::interrupt stopped it
  int components = 0;
  int componentsReused = 0;  ///< taken from the cache, not solved again
  int componentsJoined = 0;  ///< decided as parity T-joins (parity_join.h)
  std::vector<ComponentReport> componentReports;
  PresolveReport presolve;
  std::vector<int> conflictRows;       ///< when infeasible: rows that together have no solution
  std::vector<int> conflictVariables;  ///< and the variables whose bounds take part
  std::string explanation;             ///< readable, one line per row or bound or reason
};

[[nodiscard]] SolveResult solveProblem(const Problem& problem, const SolveOptions& options = {});

}  // namespace iastudio
