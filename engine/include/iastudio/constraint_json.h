#pragma once
// The constraint system as JSON (the CLI's `constraints --json`) and as text.

#include <string>

#include "iastudio/constraint_system.h"

namespace iastudio {

/// {"surfaces":[{"id","scheme","reason","vertices":[{"vertex","loop","type","angle"}],
///  "uses":[{"curve","loop","label"}]}],
///  "constraints":[{"id","kind","origin","terms":[[curve,coef]], "sense","rhs","text"}],
///  "curves":[{"id","goal","firmness","lo","hi","size"}]}
/// (hi is null when unbounded; labels are empty for surfaces that are not mapped or submapped).
[[nodiscard]] std::string constraintSystemToJson(const Model& model, const ConstraintSystem& system,
                                                 int indent = 2);

/// {"linking_sets":[{"id","volume","kind","surfaces","groups"}], "groups":[...], "paths":[{"id",
///  "volume","linking_set","source","target","from_loop","blind","uses":[{"curve","weight"}]}]}
[[nodiscard]] std::string sweepsToJson(const ConstraintSystem& system);

/// Schemes with their vertex types and labels, then every row's text, then the curve goals.
[[nodiscard]] std::string constraintSystemSummary(const Model& model,
                                                  const ConstraintSystem& system);

}  // namespace iastudio
