#pragma once
// The model as JSON (the CLI's `info --json`).

#include <string>

#include "iastudio/sweep_spec.h"
#include "iastudio/topology.h"

namespace iastudio {

/// {"source", "volumes":[{"id","shells","surfaces"}], "surfaces":[{"id","volume","geometry",
/// "loops":[[{"curve","sense"}...]...],"area","centroid"}], "curves":[{"id","geometry","length",
/// "start","end","midpoint","surfaces"}], "vertices":[{"id","point","curves"}], "bounding_box",
/// "notes"}; points as [x,y,z]. With sweeps (an example's intended sweeps), also
/// "intended_sweep":[{"volume","sources","targets"}].
[[nodiscard]] std::string modelToJson(const Model& model, const std::vector<SweepSpec>& sweeps = {},
                                      int indent = 2);

/// A short human summary: counts per kind, then one line per volume and surface.
[[nodiscard]] std::string modelSummary(const Model& model,
                                       const std::vector<SweepSpec>& sweeps = {});

}  // namespace iastudio
