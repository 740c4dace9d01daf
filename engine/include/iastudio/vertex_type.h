#pragma once
// Vertex types of a surface's loop vertices, from the interior angle (as the meshing issue
// defines them, walking with the surface on the left):
//
//   type      nominal angle  turn of the i-j walk  band of interior angles (degrees)
//   End            0            +180                [0, 45)
//   Corner        90            +90                 [45, 135)
//   Side         180              0                 [135, 225)
//   Reversal     270            -90                 [225, 360)
//
// Band edges lie halfway between nominal angles, so a tangent-continuous joint (180) is a Side
// and a drafted corner of 100 degrees is still a Corner. An angle above 315 (a slit) has no type
// of its own; it falls into Reversal and the i-j turn sums then refuse to map or submap.

#include <optional>
#include <string>

namespace iastudio {

enum class VertexType { End, Corner, Side, Reversal };

/// Type of an interior angle in radians (see the bands above).
[[nodiscard]] VertexType classifyInteriorAngle(double radians);
/// Quarter turns of the i-j walk at a vertex of this type: End 2, Corner 1, Side 0, Reversal -1.
[[nodiscard]] int quarterTurns(VertexType type);
/// "end", "corner", "side", "reversal".
[[nodiscard]] std::string vertexTypeName(VertexType type);
/// Inverse of vertexTypeName; nullopt for anything else.
[[nodiscard]] std::optional<VertexType> parseVertexType(const std::string& name);

}  // namespace iastudio
