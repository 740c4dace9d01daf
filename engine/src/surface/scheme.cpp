#include "iastudio/scheme.h"

namespace iastudio {

std::string schemeName(Scheme scheme) {
  switch (scheme) {
    case Scheme::Map:
      return "map";
    case Scheme::Submap:
      return "submap";
    case Scheme::Pave:
      return "pave";
    case Scheme::TriPrimitive:
      return "triprimitive";
  }
  return "?";
}

std::optional<Scheme> parseScheme(const std::string& name) {
  for (Scheme s : {Scheme::Map, Scheme::Submap, Scheme::Pave, Scheme::TriPrimitive})
    if (schemeName(s) == name) return s;
  return std::nullopt;
}

std::string labelName(Label label) {
  switch (label) {
    case Label::PlusI:
      return "+i";
    case Label::PlusJ:
      return "+j";
    case Label::MinusI:
      return "-i";
    case Label::MinusJ:
      return "-j";
  }
  return "?";
}

Label rotated(Label label, int quarterTurns) {
  return static_cast<Label>((((static_cast<int>(label) + quarterTurns) % 4) + 4) % 4);
}

}  // namespace iastudio
