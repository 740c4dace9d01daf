#pragma once
// Private: JSON text from a user's file, parsed with limits: nesting at most kJsonDepth deep (a
// deeper document is refused before anything recurses over it) and every parse failure,
// number overflow included ("goal": 1e999), an InputError.
//
// The depth is found by a scan of the text before parsing, not by nlohmann's parser callback:
// with a callback, each object's end looks through every element of its parent for discarded
// values, quadratic in an array's length (a 31 MB problem of 137,435 variables: 13 s of parsing).

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>

#include "iastudio/error.h"

namespace iastudio {

constexpr int kJsonDepth = 64;

/// " (" after a context, or ": " when the context has opened its parenthesis already.
[[nodiscard]] inline std::string opening(const std::string& context) {
  return context.find('(') != std::string::npos ? ": " : " (";
}

/// The deepest nesting of arrays and objects in `text`, outside strings; it stops counting once
/// past `limit`.
[[nodiscard]] inline int jsonDepth(const std::string& text, int limit) {
  int depth = 0, deepest = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

/// @throws InputError "`context` (why)", or "`context`: why)" when `context` opens a parenthesis.
[[nodiscard]] inline nlohmann::json parseJsonInput(const std::string& text,
                                                   const std::string& context) {
  if (jsonDepth(text, kJsonDepth) > kJsonDepth)
    throw InputError(context + opening(context) + "nested more than " + std::to_string(kJsonDepth) +
                     " levels deep)");
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(context + opening(context) + e.what() + ")");
  }
}

}  // namespace iastudio
