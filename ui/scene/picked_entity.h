#pragma once
// What a pick in the view hit: a model entity. VTK-free, so Qt widget headers can use it without
// pulling VTK into every translation unit that includes them.

#include "iastudio/topology.h"

namespace iastudio::ui {

struct PickedEntity {
  EntityKind kind = EntityKind::Surface;
  Id id = 0;
};

}  // namespace iastudio::ui
