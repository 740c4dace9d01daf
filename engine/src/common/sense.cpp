#include "iastudio/sense.h"

namespace iastudio {

std::string senseName(Sense sense) {
  switch (sense) {
    case Sense::Equal:
      return "=";
    case Sense::LessEqual:
      return "<=";
    case Sense::GreaterEqual:
      return ">=";
    case Sense::Even:
      return "even";
  }
  return "?";
}

std::optional<Sense> parseSense(const std::string& name) {
  for (Sense s : {Sense::Equal, Sense::LessEqual, Sense::GreaterEqual, Sense::Even})
    if (senseName(s) == name) return s;
  return std::nullopt;
}

bool senseHolds(Sense sense, __int128 activity, long rhs) {
  const __int128 d = activity - rhs;
  switch (sense) {
    case Sense::Equal:
      return d == 0;
    case Sense::LessEqual:
      return d <= 0;
    case Sense::GreaterEqual:
      return d >= 0;
    case Sense::Even:
      return d % 2 == 0 && d >= 4;
  }
  return false;
}

}  // namespace iastudio
