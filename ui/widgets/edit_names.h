#pragma once
// Undo entries named by what changed, as a user reads the History panel:
// "curve 10 goal 8 -> 12", "curve 3 firmness default -> hard, lower bound 1 -> 5".

#include <QString>

#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio::ui {

/// The changes from `before` to `after` of one curve's settings; `goal` is the goal the engine
/// gave the curve before (shown where no count was set: "goal 4.2 -> 8"). "Edit curve N" when
/// nothing differs.
[[nodiscard]] QString curveEditName(Id curve, const CurveSettings& before,
                                    const CurveSettings& after, double goal);

}  // namespace iastudio::ui
