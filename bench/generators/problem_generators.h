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

/// Random sparse rows with no model behind them, for what no generator of ours shapes: 0.6 rows
/// per variable over 2 to 6 variables each, close in numbering (`local`: within 8 columns, as a
/// model numbers neighbouring curves) or anywhere; senses =, <=, >= and even (5 : 2 : 2 : 2);
/// coefficients +-1, or with `unitCoefficients` off also +-2 and 3 (even rows keep 1s); every
/// row kept by a planted point in [1, 30] (an inequality with a slack of 0 to 3); 3 % of the
/// variables fixed there, 7 % with an upper bound above it, 3 % a lower bound below it, 10 %
/// without a goal; goals the planted values times log-normal noise (spread e^0.5).
struct RandomShape {
  int variables = 100;
  bool local = true;
  bool unitCoefficients = true;
  uint32_t seed = 1;
};

[[nodiscard]] GeneratedProblem randomProblem(const RandomShape& shape);
/// The problem of an assembly with the default fractions (paved, holes, fixed, bounded).
[[nodiscard]] Problem assemblyProblem(int blocksPerLayer, int layers, uint32_t seed);

}  // namespace iastudio::bench
