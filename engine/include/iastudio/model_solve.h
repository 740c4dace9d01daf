#pragma once
// Solving a model: its constraint system as a problem, the solver, and the paper's dynamic
// submap non-overlap rows (added as they are violated, then solved again, until none is).

#include <atomic>
#include <vector>

#include "iastudio/constraint_system.h"
#include "iastudio/solver.h"

namespace iastudio {

struct ModelSolution {
  SolveResult result;              ///< x laid out by curve id (by_id.h)
  int overlapRowsAdded = 0;        ///< non-overlap rows the loop added
  std::vector<Id> conflictCurves;  ///< when infeasible: curves of the conflicting rows and bounds
};

/// `interrupt`, when given and set from another thread, ends the solve early (SolveOptions).
[[nodiscard]] ModelSolution solveModel(const Model& model, const ConstraintSystem& system,
                                       double timeLimitSeconds = 60, SolveCache* cache = nullptr,
                                       const std::atomic<bool>* interrupt = nullptr);

/// Each curve's ratio f of its assigned count against its goal (ratio.h), by curve id - 1;
/// empty when x is not one count per curve.
[[nodiscard]] std::vector<double> curveRatios(const ConstraintSystem& system,
                                              const std::vector<long>& x);

}  // namespace iastudio
