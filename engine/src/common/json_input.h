#pragma once
// Private: JSON text from a user's file, parsed with limits: nesting at most kJsonDepth deep (a
// deeper document is refused before anything recurses over it) and every parse failure,
// number overflow included ("goal": 1e999), an InputError.

#include <nlohmann/json.hpp>
#include <string>

#include "iastudio/error.h"

namespace iastudio {

constexpr int kJsonDepth = 64;

/// " (" after a context, or ": " when the context has opened its parenthesis already.
[[nodiscard]] inline std::string opening(const std::string& context) {
  return context.find('(') != std::string::npos ? ": " : " (";
}

/// @throws InputError "`context` (why)", or "`context`: why)" when `context` opens a parenthesis.
[[nodiscard]] inline nlohmann::json parseJsonInput(const std::string& text,
                                                   const std::string& context) {
  struct TooDeep {};
  try {
    return nlohmann::json::parse(text,
                                 [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
                                   if (depth > kJsonDepth) throw TooDeep{};
                                   return true;
                                 });
  } catch (const TooDeep&) {
    throw InputError(context + opening(context) + "nested more than " + std::to_string(kJsonDepth) +
                     " levels deep)");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(context + opening(context) + e.what() + ")");
  }
}

}  // namespace iastudio
