#pragma once
// Undo entries named by what changed, as a user reads the History panel:
// "curve 10 goal 8 -> 12", "curve 3 firmness default -> hard, lower bound 1 -> 5",
// "surface 4 scheme automatic -> pave", "volume 1 size inherited -> 2.5".

#include <QString>

#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio::ui {

/// The changes from `before` to `after` of one curve's settings; `goal` is the goal the engine
/// gave the curve before (shown where no count was set: "goal 4.2 -> 8"). "Edit curve N" when
/// nothing differs.
[[nodiscard]] QString curveEditName(Id curve, const CurveSettings& before,
                                    const CurveSettings& after, double goal);

/// "`what` before -> after" (e.g. "surface 4 scheme automatic -> pave").
[[nodiscard]] QString changeName(const QString& what, const QString& before, const QString& after);
/// A size as the History panel shows it, `unset` when there is none.
[[nodiscard]] QString sizeText(const std::optional<double>& size, const QString& unset);

}  // namespace iastudio::ui
