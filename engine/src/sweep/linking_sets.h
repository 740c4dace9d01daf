#pragma once
// Private: the paper's linking sets ("Sweepable Volumes and Volume Interval Constraints"): with
// the sources and targets removed, the linking surfaces fall into sets connected through shared
// curves; each is the outer shell, a through hole, a blind hole or a boss/step.
//
// Classification (by the super-vertices a set touches, and through which sub-vertex):
//  - touches a source and a target: the outer shell when it meets every one through its outer
//    sub-vertex, else a through hole;
//  - touches only sources (or only targets): a blind hole when the super-vertex it meets through
//    an outer sub-vertex (the hole's bottom) lies further along the sweep than the one it meets
//    through an inner sub-vertex (the opening) for a source-side hole, or before it for a
//    target-side hole; otherwise a boss or step (a cylinder standing on a source, Figure 2).

#include <map>
#include <vector>

#include "iastudio/sweep.h"
#include "sweep/super_vertices.h"
#include "sweep/sweep_context.h"

namespace iastudio {

struct LinkingSets {
  std::vector<LinkingSet> list;  ///< id N at position N - 1
  std::map<Id, int> ofSurface;   ///< linking surface -> its set
};

/// @throws InputError when a set touches only one super-vertex (it cannot be swept).
[[nodiscard]] LinkingSets findLinkingSets(const SweepContext& context,
                                          const SuperVertices& superVertices);

}  // namespace iastudio
