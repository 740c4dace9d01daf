#pragma once
// The paper's example solids, built with the geometry kernel, each with its intended sweep.
//
// Sweep convention of every example (docs/paper-figures.md): sweep along -z, top down. A planar
// surface whose outward normal is +z is a source, one whose outward normal is -z a target; every
// other surface is a linking surface (sweep.h's intendedSweeps designates them).

#include <optional>
#include <string>
#include <vector>

#include "iastudio/topology.h"

namespace iastudio {

struct ExampleInfo {
  std::string name;         ///< "cam-shaft", or "plate-holes-N" for the parametric family
  std::string description;  ///< one line
};

/// All examples, in a fixed order. The parametric plate is listed as "plate-holes-N".
[[nodiscard]] std::vector<ExampleInfo> listExamples();

/// Builds an example by name ("plate-holes-12" for N = 12, 1 <= N <= 10000).
/// @throws InputError for an unknown name or an N out of range.
[[nodiscard]] Model buildExample(const std::string& name);

/// The direction a built-in example is meant to be swept in (every example: -z); nullopt for a
/// model that is not a built-in example.
[[nodiscard]] std::optional<Vec3> intendedSweepDirection(const Model& model);

}  // namespace iastudio
