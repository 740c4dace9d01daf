#include "iastudio/model_solve.h"
#include "iastudio/ratio.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "iastudio/model_problem.h"

namespace iastudio {

ModelSolution solveModel(const Model& model, const ConstraintSystem& system,
                         double timeLimitSeconds, SolveCache* cache,
                         const std::atomic<bool>* interrupt) {
  ModelSolution solution;
  // One limit for the whole loop: each round gets what the earlier ones left.
  const auto start = std::chrono::steady_clock::now();
  auto timeLeft = [&] {
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    return std::max(0.0, timeLimitSeconds - spent.count());
  };
  Problem problem = problemFromSystem(model, system);
  SolveOptions options;
  options.timeLimitSeconds = timeLimitSeconds;
  options.cache = cache;
  options.interrupt = interrupt;
  solution.result = solveProblem(problem, options);
  for (int round = 0; round < 20 && !solution.result.x.empty() && !solution.result.interrupted;
       ++round) {
    bool added = false;
    for (const SurfaceAnalysis& a : system.surfaces) {
      if (auto row = findSubmapOverlap(model, a, solution.result.x)) {
        ProblemRow extra;
        for (const Term& t : row->terms) extra.terms.push_back({columnOf(t.curve), t.coefficient});
        extra.sense = Sense::GreaterEqual;
        extra.rhs = row->rhs;
        extra.name = row->text;
        problem.rows.push_back(extra);
        added = true;
        ++solution.overlapRowsAdded;
      }
    }
    if (!added || timeLeft() <= 0) break;
    options.timeLimitSeconds = timeLeft();
    solution.result = solveProblem(problem, options);
  }
  std::set<Id> conflict;
  for (int r : solution.result.conflictRows)
    for (const auto& [c, a] : problem.rows[static_cast<size_t>(r)].terms)
      conflict.insert(curveOfColumn(c));
  for (int j : solution.result.conflictVariables) conflict.insert(curveOfColumn(j));
  solution.conflictCurves.assign(conflict.begin(), conflict.end());
  return solution;
}

std::vector<double> curveRatios(const ConstraintSystem& system, const std::vector<long>& x) {
  if (x.size() != system.curves.size()) return {};
  std::vector<double> ratios;
  ratios.reserve(x.size());
  for (const CurveGoal& g : system.curves)
    ratios.push_back(goalRatio(g.goal, x[static_cast<size_t>(g.curve - 1)]));
  return ratios;
}

}  // namespace iastudio
