#pragma once
// How a volume is swept: its source and target surfaces, given as ids, or by a direction
// (planar surfaces facing against it are sources, those facing along it targets), or to be found
// automatically. The user's settings hold the request; the sweep analysis holds it resolved
// (resolveSweep in sweep.h fills in the sources and targets).

#include <optional>
#include <string>
#include <vector>

#include "iastudio/topology.h"
#include "iastudio/vec3.h"

namespace iastudio {

struct SweepSpec {
  Id volume = 0;
  std::vector<Id> sources;
  std::vector<Id> targets;
  std::optional<Vec3> direction;  ///< designated by direction (or the direction found)
  bool automatic = false;         ///< find a direction (a request; resolved specs say false)
  std::string choice;             ///< a found direction: why it was chosen (resolved specs; a note)
};

}  // namespace iastudio
