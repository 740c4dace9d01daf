#pragma once
// The paper's example solids, built with the geometry kernel, each with its intended sweep.
//
// Sweep convention of every example (see shared/notes/paper-notes.md): sweep along -z, top down.
// A planar surface whose outward normal is +z is a source, one whose outward normal is -z a target;
// every other surface is a linking surface.

#include <string>
#include <vector>

#include "iastudio/topology.h"

namespace iastudio {

struct ExampleInfo {
  std::string name;         ///< "cam-shaft", or "plate-holes-N" for the parametric family
  std::string description;  ///< one line
};

/// Sources and targets of one volume, as surface ids.
struct SweepDesignation {
  Id volume = 0;
  std::vector<Id> sources;
  std::vector<Id> targets;
};

/// All examples, in a fixed order. The parametric plate is listed as "plate-holes-N".
[[nodiscard]] std::vector<ExampleInfo> listExamples();

/// Builds an example by name ("plate-holes-12" for N = 12, 1 <= N <= 10000).
/// @throws InputError for an unknown name or an N out of range.
[[nodiscard]] Model buildExample(const std::string& name);

/// The intended sweep of a built-in example (every example sweeps along -z); empty for a model
/// that is not a built-in example.
[[nodiscard]] std::vector<SweepDesignation> intendedSweep(const Model& model);

/// The examples' convention applied to any model: per volume, planar surfaces whose outward normal
/// points against `direction` are sources, those pointing along it are targets (within 1e-6).
[[nodiscard]] std::vector<SweepDesignation> designateSweepsByDirection(const Model& model,
                                                                       Vec3 direction);

}  // namespace iastudio
