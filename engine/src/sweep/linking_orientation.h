#pragma once
// Private: the orientation of a sweep's linking surfaces and the +1/-1/0 weight of every linking
// curve (sweep.h, "Weights"; the paper's "Constraint Formulation": "Any edge being traversed in
// the sweep direction is given a weight of one, opposite the sweep direction is given a weight of
// negative one, and perpendicular to the sweep direction is given a weight of zero").

#include "iastudio/by_id.h"
#include "sweep/sweep_context.h"

namespace iastudio {

/// Normal of a surface near a point, out of `volume` (one of its owners: a merged surface faces
/// out of one and into the other); the plane normal where the kernel cannot tell.
[[nodiscard]] Vec3 outwardNormal(const Model& model, Id surface, Id volume, Vec3 at);

/// Turns each linking surface's labels so that +j runs along the sweep and returns every curve's
/// weight along its own direction (+1 along the sweep, -1 against, 0 across; 0 for curves on no
/// linking surface).
/// @throws InputError prefixed with the volume ("volume 1: surface 7 touches no source or target").
[[nodiscard]] ById<int> linkingCurveWeights(const SweepContext& context);

}  // namespace iastudio
