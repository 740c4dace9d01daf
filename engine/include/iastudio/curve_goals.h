#pragma once
// Each curve's goal (real-valued number of intervals), firmness and bounds, from the user's
// sizes and counts, as in Cubit.

#include <optional>
#include <vector>

#include "iastudio/by_id.h"
#include "iastudio/settings.h"
#include "iastudio/topology.h"

namespace iastudio {

struct CurveGoal {
  Id curve = 0;
  double goal = 1;  ///< real-valued target; at least 1
  Firmness firmness = Firmness::Default;
  long lo = 1;
  std::optional<long> hi;  ///< none: unbounded
  double size = 0;         ///< the size the goal came from (0 for an explicit count)
};

/// The most intervals a goal may ask for: the solver's documented range of values (2^40), so a
/// size of 1e-300 is refused by name here instead of reaching the solver as an infinite goal.
constexpr double kLargestGoal = 1099511627776.0;

/// Curve goals from sizes and explicit counts. Size precedence: the curve's own, else the
/// smallest size set on a surface using it, else the smallest set on a volume holding it, else
/// the default size. goal = max(1, length / size). A hard count fixes both bounds.
/// @throws InputError naming the curve when its goal is beyond kLargestGoal.
[[nodiscard]] ById<CurveGoal> curveGoals(const Model& model, const Settings& settings);

}  // namespace iastudio
