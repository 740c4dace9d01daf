#pragma once
// The interval-assignment solver: integers x that satisfy every row and bound and whose sorted
// ratio vector (FORMAT.md: f = x/g above the goal, g/x below) is lexicographically smallest.
//
// Method (the paper's "high fidelity" idea, made exact on integers):
//  1. Components: rows split the variables into independent problems, solved in parallel.
//  2. Parity only: a component whose rows only ask for even sums (paved surfaces), each variable
//     in at most two of them, is a minimum-cost T-join with exact lexicographic weights, solved
//     by shortest paths and a blossom matching in milliseconds (parity_join.h); when the rows'
//     minimum sums hold at its point, that point is the proved optimum. Otherwise:
//  3. Ideal point: each variable at its own best integer; when the rows allow it (auxiliary
//     variables solved by a small integer program), that is optimal and the solve stops.
//  4. Levels: the largest ratio v1 is the smallest value for which an integer point has every
//     f <= v1 (a binary search over the finitely many ratio values, each step an integer
//     feasibility program: f <= t is a box on x); then the fewest variables that must sit at v1
//     (an integer program minimising binaries); then the next value with at most that many
//     above it, and so on. Every value and count is proved by lp_solve, so the vector is the
//     exact lexicographic optimum; a time limit returns the best point found, marked feasible.
//  With a SolveCache, components whose data an edit did not touch reuse their proved optimum.
//  5. Infeasible: a deletion filter finds an irreducible set of rows (and then bounds) that
//     has no integer point, for the explanation.
// lp_solve stays inside ilp.cpp, LEMON inside parity_join.cpp.

#include <string>
#include <vector>

#include "iastudio/problem.h"
#include "iastudio/solve_cache.h"

namespace iastudio {

enum class SolveStatus { Optimal, Feasible, Infeasible, TimeLimit, Error };
/// "optimal", "feasible-not-proved-optimal", "infeasible", "time-limit", "error".
[[nodiscard]] std::string solveStatusName(SolveStatus status);

struct SolveOptions {
  double timeLimitSeconds = 60;
  int threads = 2;
  SolveCache* cache = nullptr;  ///< optional: reuse and keep optimal components (thread-safe)
  bool parityJoin = true;  ///< parity-only components as T-joins; false: the general method only
};

struct SolveResult {
  SolveStatus status = SolveStatus::Error;
  std::vector<long> x;         ///< one value per variable (empty when infeasible)
  std::vector<double> ratios;  ///< sorted decreasing
  double seconds = 0;
  int components = 0;
  int componentsReused = 0;  ///< taken from the cache, not solved again
  int componentsJoined = 0;  ///< decided (optimal or infeasible) as parity T-joins (parity_join.h)
  std::vector<int> conflictRows;       ///< when infeasible: rows that together have no solution
  std::vector<int> conflictVariables;  ///< and the variables whose bounds take part
  std::string explanation;             ///< readable, one line per row or bound
};

[[nodiscard]] SolveResult solveProblem(const Problem& problem, const SolveOptions& options = {});

}  // namespace iastudio
