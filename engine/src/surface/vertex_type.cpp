#include "iastudio/vertex_type.h"

#include <cmath>

namespace iastudio {

VertexType classifyInteriorAngle(double radians) {
  const double degrees = radians * 180.0 / M_PI;
  if (degrees < 45) return VertexType::End;
  if (degrees < 135) return VertexType::Corner;
  if (degrees < 225) return VertexType::Side;
  return VertexType::Reversal;
}

int quarterTurns(VertexType type) {
  switch (type) {
    case VertexType::End:
      return 2;
    case VertexType::Corner:
      return 1;
    case VertexType::Side:
      return 0;
    case VertexType::Reversal:
      return -1;
  }
  return 0;
}

std::string vertexTypeName(VertexType type) {
  switch (type) {
    case VertexType::End:
      return "end";
    case VertexType::Corner:
      return "corner";
    case VertexType::Side:
      return "side";
    case VertexType::Reversal:
      return "reversal";
  }
  return "?";
}

std::optional<VertexType> parseVertexType(const std::string& name) {
  for (VertexType t : {VertexType::End, VertexType::Corner, VertexType::Side, VertexType::Reversal})
    if (vertexTypeName(t) == name) return t;
  return std::nullopt;
}

}  // namespace iastudio
