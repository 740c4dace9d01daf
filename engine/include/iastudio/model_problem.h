#pragma once
// The boundary between the constraint stage and the solver: a model's constraint system as a
// plain Problem. Column j is curve j + 1 (the engine's layout, by_id.h); row r is constraint row
// r + 1, so the solver's answers (conflicting rows, intervals) map back without a table.

#include "iastudio/constraint_system.h"
#include "iastudio/problem.h"

namespace iastudio {

/// One variable per curve (goal, bounds; a hard count fixes both bounds), one row per constraint
/// row, named by the row's text.
[[nodiscard]] Problem problemFromSystem(const Model& model, const ConstraintSystem& system);

/// The column of curve `curve`, and the curve of column `column`.
[[nodiscard]] inline int columnOf(Id curve) { return curve - 1; }
[[nodiscard]] inline Id curveOfColumn(int column) { return column + 1; }

}  // namespace iastudio
