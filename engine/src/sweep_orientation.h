#pragma once
// Private: the orientation of a sweep's linking surfaces (sweep.h, "Weights").

#include <set>
#include <string>
#include <vector>

#include "iastudio/surface_analysis.h"
#include "iastudio/topology.h"

namespace iastudio {

/// Outward normal of a surface near a point; the plane normal where the kernel cannot tell.
[[nodiscard]] Vec3 outwardNormal(const Model& model, Id surface, Vec3 at);

/// Turns each linking surface's labels so that +j runs along the sweep and returns every curve's
/// weight along its own direction (+1 along the sweep, -1 against, 0 across), indexed by curve id
/// (0 for curves on no linking surface).
/// @throws InputError prefixed with `who` ("volume 1: surface 7 touches no source or target").
[[nodiscard]] std::vector<int> linkingCurveWeights(
    const Model& model, const std::vector<SurfaceAnalysis>& analyses, const std::set<Id>& sources,
    const std::set<Id>& targets, const std::set<Id>& linking, const std::string& who);

}  // namespace iastudio
