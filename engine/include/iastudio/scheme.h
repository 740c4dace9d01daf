#pragma once
// Surface meshing schemes and the i-j labels of curve uses.

#include <optional>
#include <string>

namespace iastudio {

enum class Scheme { Map, Submap, Pave, TriPrimitive };

/// "map", "submap", "pave", "triprimitive".
[[nodiscard]] std::string schemeName(Scheme scheme);
[[nodiscard]] std::optional<Scheme> parseScheme(const std::string& name);

/// Direction of a curve use in the surface's abstract i-j space. The values are quarter turns
/// counter-clockwise from +i, so turning left adds one.
enum class Label { PlusI = 0, PlusJ = 1, MinusI = 2, MinusJ = 3 };

/// "+i", "+j", "-i", "-j".
[[nodiscard]] std::string labelName(Label label);
/// The label after `quarterTurns` counter-clockwise quarter turns (negative: clockwise).
[[nodiscard]] Label rotated(Label label, int quarterTurns);
[[nodiscard]] inline bool isI(Label label) {
  return label == Label::PlusI || label == Label::MinusI;
}
[[nodiscard]] inline bool isPlus(Label label) {
  return label == Label::PlusI || label == Label::PlusJ;
}

}  // namespace iastudio
