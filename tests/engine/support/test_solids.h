#pragma once
// Small solids the examples do not cover, built with the kernel for tests only: extruded polygon
// profiles with polygonal holes (a U-block, a plate with a square hole, random profiles).

#include <string>
#include <utility>
#include <vector>

#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio::test {

using Polygon = std::vector<std::pair<double, double>>;

/// Extrudes the outer polygon (counter-clockwise) with polygonal holes from z = 0 to `height`
/// and imports it through a BREP file, as a user's model would come in.
[[nodiscard]] Model extrudedProfile(const Polygon& outer, const std::vector<Polygon>& holes,
                                    double height);

/// A blind hole of a random sweep solid: a cylinder cut from the top or the bottom.
struct BlindHole {
  double x = 0, y = 0, radius = 0;
  bool fromTop = true;
  int depth = 1;
};

/// A random extrusion (along z, height `height`) of a star-shaped polygon with polygonal through
/// holes and cylindrical blind holes from the top and the bottom.
struct RandomSweepSolid {
  Model model;
  int height = 0;
  std::vector<BlindHole> blind;
  int throughHoles = 0;
};
[[nodiscard]] RandomSweepSolid randomSweepSolid(unsigned seed);

/// A random part with the features real swept parts have, for the quad-face property test:
/// profiles star, L (its outer edge slanted by up to 1), U and T, some convex and re-entrant
/// vertical edges rounded, cylindrical bosses on top, through holes (cylinders or prisms), blind
/// holes from the top, the bottom or both (coaxial), every cylinder's seam in a random direction
/// and the whole part turned about z by a random angle. Heights and depths are whole numbers.
struct FeatureSolid {
  Model model;
  std::string profile;  ///< "star", "L", "U" or "T"
  int height = 0;
  int roundedEdges = 0, bosses = 0, throughHoles = 0, blindTop = 0, blindBottom = 0;
  int coaxialPairs = 0;
};
[[nodiscard]] FeatureSolid randomFeatureSolid(unsigned seed);

/// The message of the InputError that buildConstraintSystem throws, or "no error".
[[nodiscard]] std::string buildFailure(const Model& model, const Settings& settings);

/// The curve whose midpoint is `p` (within 1e-6). Fails the test when there is none.
[[nodiscard]] Id curveAt(const Model& model, Vec3 p);
/// The surface whose centroid is `p` (within 1e-6).
[[nodiscard]] Id surfaceAt(const Model& model, Vec3 p);

}  // namespace iastudio::test
