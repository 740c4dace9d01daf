#pragma once
// The interval-assignment problem of a model: one integer variable per curve with its goal,
// firmness and bounds (curve_goals.h); the rows of every surface's scheme (scheme_rows.h), of the
// user and of every swept volume (sweep.h); and the exact reduction of the equality rows
// (reduction.h), kept as a diagnostic: the solver gets every row.
//
// Decision: a target of a swept volume is meshed by projecting the sources' meshes, so its own
// scheme adds no rows (the sweep's rows and the linking surfaces fix its boundary).

#include <optional>
#include <vector>

#include "iastudio/by_id.h"
#include "iastudio/constraint.h"
#include "iastudio/curve_goals.h"
#include "iastudio/reduction.h"
#include "iastudio/scheme_rows.h"
#include "iastudio/settings.h"
#include "iastudio/submap_overlap.h"
#include "iastudio/surface_analysis.h"
#include "iastudio/sweep.h"
#include "iastudio/topology.h"

namespace iastudio {

struct ConstraintSystem {
  ById<SurfaceAnalysis> surfaces;   ///< one per surface
  std::vector<ConstraintRow> rows;  ///< row id N at position N - 1 (see row())
  ById<CurveGoal> curves;           ///< one per curve
  std::vector<VolumeSweep> sweeps;  ///< one per swept volume
  /// Volumes asked to sweep automatically that no direction fits, each with the reason ("volume
  /// 10: no sweep direction fits: ..."): left unswept (their faces meshed by their schemes), so
  /// one such volume never refuses the others.
  std::vector<std::string> unswept;
  Reduction reduction;  ///< of every equality row and fixed curve
  /// Names the surfaces, rows, sweeps and reduction: rebuildGoals keeps it, every build takes a
  /// new one. Two systems with the same number differ at most in the curves' goals and bounds,
  /// so what a view drew from the one's sweeps and rows stands for the other (a goal edit).
  unsigned long long structure = 0;

  /// The row with id `id` (1-based). @throws Error when there is none.
  [[nodiscard]] const ConstraintRow& row(int id) const {
    if (id < 1 || id > static_cast<int>(rows.size()))
      throw Error("row " + std::to_string(id) + " does not exist");
    return rows[static_cast<size_t>(id - 1)];
  }
};

/// Validates the settings, analyses every surface, builds every designated sweep, collects all
/// rows (surface, user, volume) and reduces the equalities. An inconsistent system is not an
/// exception: see `reduction.consistent()`.
/// @throws InputError for invalid settings, an impossible scheme override or a designated sweep
///         (by surfaces or direction) that does not fit its volume.
[[nodiscard]] ConstraintSystem buildConstraintSystem(const Model& model, const Settings& settings);

/// The system for `settings` made from `base`, the system of `baseSettings`, when the two differ
/// only in what sets curve goals and bounds (sizes at any level, a curve's count, firmness and
/// bounds, the closed-curve minimum) and every fixed curve stays fixed at the same count: the
/// rows, the sweeps and the reduction are then those of `base`, and only the curves' goals and
/// bounds are made again (a goal edit on 9,000 curves in milliseconds instead of a whole build).
/// Nothing when anything else differs: build anew. The result equals
/// buildConstraintSystem(model, settings).
/// @throws InputError for invalid settings, as buildConstraintSystem.
[[nodiscard]] std::optional<ConstraintSystem> rebuildGoals(const ConstraintSystem& base,
                                                           const Settings& baseSettings,
                                                           const Model& model,
                                                           const Settings& settings);

/// The system for `settings` after an edit from `baseSettings` (whose system is `base`): by
/// rebuildGoals where it applies, else by buildConstraintSystem. What the GUI's edits, undo and
/// redo use.
/// @throws InputError for invalid settings, as buildConstraintSystem.
[[nodiscard]] ConstraintSystem systemAfterEdit(const ConstraintSystem& base,
                                               const Settings& baseSettings, const Model& model,
                                               const Settings& settings);

}  // namespace iastudio
