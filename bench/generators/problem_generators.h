#pragma once
// Seeded generators of interval-assignment problems the project measures itself on, beside
// Cubit's own (bench/problems): the same problems with other goals, and mixed problems shaped
// like swept, mapped and paved assemblies with a planted feasible point.

#include <cstdint>
#include <string>
#include <vector>

#include "iastudio/problem.h"

namespace iastudio::bench {

/// The problem with every goal replaced by length / size for a seeded random length (log-normal,
/// median 6, spread e^1): goals no longer agree with the rows, so the ideal point is gone.
[[nodiscard]] Problem perturbGoals(const Problem& problem, uint32_t seed);

/// An assembly of swept blocks: `layers` layers, each a random guillotine partition of a
/// rectangle into `blocksPerLayer` blocks, stacked so each level's cap faces are the overlay of
/// the partitions below and above (T-junctions in plan and along every side face). Rows:
///  - side faces (mapped): bottom curves = top curves (2-8 terms), left vertical = right vertical;
///  - cap faces: mapped (north = south, east = west), or paved (`paved` of them, and every face
///    with a hole): boundary even and at least 4;
///  - holes (`holes` of the blocks): through one layer (hole wall mapped, its seam = the layer),
///    or blind from either side (a paved disc bottom, "layer - depth >= 1");
///  - `fixed` of the curves fixed to the planted value, `bounded` given an upper bound above it.
/// Goals come from the geometric lengths and a size; the planted point comes from a coarser,
/// shifted grid, so it is feasible but not the optimum.
struct AssemblyShape {
  int blocksPerLayer = 6;
  int layers = 2;
  double paved = 0.2, holes = 0.2, fixed = 0.02, bounded = 0.05;
  uint32_t seed = 1;
};

struct GeneratedProblem {
  Problem problem;
  std::vector<long> planted;  ///< a feasible point
};

[[nodiscard]] GeneratedProblem assemblyProblem(const AssemblyShape& shape);
/// The problem of an assembly with the default fractions (paved, holes, fixed, bounded).
[[nodiscard]] Problem assemblyProblem(int blocksPerLayer, int layers, uint32_t seed);

}  // namespace iastudio::bench
