#pragma once
// Per surface: vertex types (with the user's overrides), the automatic or user scheme, and the
// i-j labels of every curve use (paper, "Submapping Constraints").
//
// Labelling: each loop is walked in its stored order (outer loops counter-clockwise, holes
// clockwise, seen from outside); the first use of the outer loop is +i and the label turns at
// every vertex by its type (Corner +90, Reversal -90, End +180, Side 0). A hole's first label is
// chosen so that its directions agree with the outer loop's on planar surfaces (on curved
// surfaces it starts at +i; the per-loop rows do not depend on that choice). The turns must sum
// to +360 on the outer loop and -360 on each hole, else the surface cannot be mapped or submapped.
//
// Automatic scheme: map when the surface has one loop whose only non-Side vertices are exactly
// four Corners; else submap when the turn sums hold; else triprimitive when it has one loop whose
// only non-Side vertices are exactly three Corners; else pave.

#include <optional>
#include <string>
#include <vector>

#include "iastudio/scheme.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"
#include "iastudio/vertex_type.h"

namespace iastudio {

struct LoopLabels {
  Id loop = 0;
  bool outer = true;
  std::vector<VertexType> vertexTypes;  ///< at Loop::vertices[k]
  std::vector<Label> labels;            ///< of Loop::uses[k]
  int turns = 0;                        ///< sum of quarter turns around the loop
};

struct SurfaceAnalysis {
  Id surface = 0;
  Scheme scheme = Scheme::Pave;
  bool userScheme = false;
  std::string reason;             ///< why this scheme: "4 corners: map", "user: pave", ...
  std::vector<LoopLabels> loops;  ///< in the surface's loop order
  int corners = 0, ends = 0, reversals = 0;
  bool labelsValid = false;  ///< the turn sums hold (labels mean something)
};

/// Analyses one surface. @throws InputError when the user's scheme cannot apply, with the reason
/// ("surface 7: 3 corners, cannot map").
[[nodiscard]] SurfaceAnalysis analyzeSurface(const Model& model, Id surface,
                                             const SurfaceSettings* settings = nullptr);

/// "outer loop 7" or "inner loop 9": how rows and messages name a loop.
[[nodiscard]] std::string loopName(const LoopLabels& loop);

/// Why `scheme` cannot mesh the analysed surface, or nullopt when it can.
[[nodiscard]] std::optional<std::string> schemeRefusal(const SurfaceAnalysis& analysis,
                                                       Scheme scheme);

}  // namespace iastudio
