#pragma once
// How a row's sum relates to its right-hand side: one meaning everywhere in the engine (the
// constraint rows of a model, the solver's problems and the ia-problem/1 files).

#include <optional>
#include <string>

namespace iastudio {

/// `Even`: sum - rhs is an even number of at least 4 (sum = rhs + 2k, k >= 2): a paved face's
/// boundary (rhs 0: even and at least 4), a triprimitive's (rhs 2: even and at least 6).
enum class Sense { Equal, LessEqual, GreaterEqual, Even };

/// "=", "<=", ">=", "even".
[[nodiscard]] std::string senseName(Sense sense);
/// Inverse of senseName; nullopt for anything else.
[[nodiscard]] std::optional<Sense> parseSense(const std::string& name);

/// Whether a row whose terms sum to `activity` holds. 128-bit, so no sum of 64-bit products of
/// the documented input range can overflow.
[[nodiscard]] bool senseHolds(Sense sense, __int128 activity, long rhs);

}  // namespace iastudio
