#pragma once
// The interval-assignment problem of a model: one integer variable per curve with its goal,
// firmness and bounds; the rows of every surface's scheme, of the user and of every swept
// volume (sweep.h); and the exact reduction of the equality rows.
//
// Decision: a target of a swept volume is meshed by projecting the sources' meshes, so its own
// scheme adds no rows (the sweep's rows and the linking surfaces fix its boundary).

#include <optional>
#include <vector>

#include "iastudio/constraint.h"
#include "iastudio/reduction.h"
#include "iastudio/settings.h"
#include "iastudio/surface_analysis.h"
#include "iastudio/sweep.h"
#include "iastudio/topology.h"

namespace iastudio {

struct CurveGoal {
  Id curve = 0;
  double goal = 1;  ///< real-valued target; at least 1
  Firmness firmness = Firmness::Default;
  long lo = 1;
  std::optional<long> hi;  ///< none: unbounded
  double size = 0;         ///< the size the goal came from (0 for an explicit count)
};

struct ConstraintSystem {
  std::vector<SurfaceAnalysis> surfaces;  ///< index = surface id - 1
  std::vector<ConstraintRow> rows;        ///< row id = index + 1
  std::vector<CurveGoal> curves;          ///< index = curve id - 1
  std::vector<VolumeSweep> sweeps;        ///< one per swept volume
  Reduction reduction;                    ///< of every equality row and fixed curve
};

/// Curve goals from sizes and explicit counts. Size precedence: the curve's own, else the
/// smallest size set on a surface using it, else the smallest set on a volume holding it, else
/// the default size. goal = max(1, length / size).
[[nodiscard]] std::vector<CurveGoal> curveGoals(const Model& model, const Settings& settings);

/// The rows of one analysed surface (its scheme's rows and its loop minimum), numbered from
/// `firstId`. Trivially true rows (every coefficient cancels, as for a seam) are dropped.
/// Without `schemeRows` only the loop minimum is written (a swept volume's target).
///   map/submap: per loop, sum(+i) = sum(-i) and sum(+j) = sum(-j)       (paper eqs. 3, 4)
///   pave: the sum over all loops is even (coefficients taken mod 2) and at least 4
///   triprimitive: the sum is even and at least 6; each side <= the other two - 2
///   loop minimum m: each loop's sum >= m
[[nodiscard]] std::vector<ConstraintRow> surfaceRows(const Model& model,
                                                     const SurfaceAnalysis& analysis,
                                                     const SurfaceSettings* settings, int firstId,
                                                     bool schemeRows = true);

/// Validates the settings, analyses every surface, builds every designated sweep, collects all
/// rows (surface, user, volume) and reduces the equalities. An inconsistent system is not an
/// exception: see `reduction.consistent()`.
/// @throws InputError for invalid settings, an impossible scheme override or a sweep that does
///         not fit its volume.
[[nodiscard]] ConstraintSystem buildConstraintSystem(const Model& model, const Settings& settings);

/// Where a submapped surface self-overlaps in i-j space under an assignment (intervals indexed
/// by curve id - 1): the violated row, else nullopt. Each loop is laid out twice, once with the
/// curves' lengths (the reference, which a valid surface does not overlap) and once with the
/// assigned intervals; two parallel uses of a loop that face each other in the reference must
/// keep their order, at least one interval apart. The row says that: s * (sum of the signed
/// intervals between them) >= 1. The paper adds these rows dynamically, as they are violated.
/// Overlaps between different loops (a hole against the outer boundary) are not checked.
[[nodiscard]] std::optional<ConstraintRow> findSubmapOverlap(const Model& model,
                                                             const SurfaceAnalysis& analysis,
                                                             const std::vector<long>& intervals);

}  // namespace iastudio
