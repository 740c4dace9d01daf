#pragma once
// Private: what every step of a volume's sweep analysis reads: the model, the surfaces' schemes
// and labels, the designation as sets, and the sweep direction.

#include <set>
#include <string>

#include "iastudio/by_id.h"
#include "iastudio/error.h"
#include "iastudio/surface_analysis.h"
#include "iastudio/sweep_spec.h"
#include "iastudio/topology.h"

namespace iastudio {

struct SweepContext {
  const Model& model;
  const ById<SurfaceAnalysis>& analyses;
  SweepSpec spec;
  std::set<Id> sources, targets, linking;
  Vec3 direction;   ///< unit, from sources to targets
  std::string who;  ///< "volume 1": the prefix of every message

  [[noreturn]] void fail(const std::string& why) const { throw InputError(who + ": " + why); }
  [[nodiscard]] bool isSourceOrTarget(Id surface) const {
    return sources.count(surface) > 0 || targets.count(surface) > 0;
  }
  /// Whether a curve bounds a source or target surface.
  [[nodiscard]] bool onSourceOrTarget(Id curve) const {
    for (Id s : model.curve(curve).surfaces)
      if (isSourceOrTarget(s)) return true;
    return false;
  }
};

}  // namespace iastudio
