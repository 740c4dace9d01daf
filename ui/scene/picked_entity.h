#pragma once
// What a pick in the view hit: a model entity. VTK-free, so Qt widget headers can use it without
// pulling VTK into every translation unit that includes them.

#include "iastudio/topology.h"

namespace iastudio::ui {

struct PickedEntity {
  EntityKind kind = EntityKind::Surface;
  Id id = 0;
};

/// What a click or hover may hit (View > Pick): a curve in front of a surface wins unless only
/// surfaces are picked; a surface is found behind its curves when only surfaces are.
enum class PickFilter { CurvesAndSurfaces, CurvesOnly, SurfacesOnly };

}  // namespace iastudio::ui
