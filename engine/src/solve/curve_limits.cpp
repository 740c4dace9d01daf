#include "iastudio/curve_limits.h"

#include <sstream>

#include "iastudio/error.h"
#include "iastudio/ratio.h"

namespace iastudio {

namespace {

/// What breaks `row` when the curve's count moves by `delta` alone, or "" when nothing does.
std::string broken(const ConstraintRow& row, const std::vector<long>& moved, long delta) {
  if (row.satisfiedBy(moved)) return "";
  switch (row.sense) {
    case Sense::Equal:
      return "an equality";
    case Sense::LessEqual:
      return "already at its upper limit";
    case Sense::GreaterEqual:
      return "already at its lower limit";
    case Sense::Even:
      return (delta % 2 != 0) ? "parity: the sum must stay even" : "already at its minimum sum";
  }
  return "broken";
}

std::string plural(long n) { return std::to_string(n) + (n == 1 ? " interval" : " intervals"); }

}  // namespace

CurveLimits curveLimits(const ConstraintSystem& system, const std::vector<long>& intervals,
                        Id curve) {
  if (curve < 1 || static_cast<size_t>(curve) > system.curves.size())
    throw Error(displayName(EntityKind::Curve, curve) + " does not exist");
  if (intervals.size() != system.curves.size())
    throw Error("an assignment of " + std::to_string(intervals.size()) + " counts for " +
                std::to_string(system.curves.size()) + " curves");
  const CurveGoal& g = system.curves[curve];
  CurveLimits out;
  out.curve = curve;
  out.assigned = intervalOf(intervals, curve);
  out.goal = g.goal;
  out.ratio = goalRatio(g.goal, out.assigned);
  for (const int d : {+1, -1})
    if (compareRatios(goalRatio(g.goal, out.assigned + d), out.ratio) < 0) out.direction = d;
  if (out.direction == 0) return out;
  // The rows holding the curve, found once for both moves.
  std::vector<const ConstraintRow*> rows;
  for (const ConstraintRow& row : system.rows)
    for (const Term& t : row.terms)
      if (t.curve == curve) {
        rows.push_back(&row);
        break;
      }
  std::vector<long> moved = intervals;
  long& x = moved[static_cast<size_t>(curve - 1)];
  for (const long step : {1L, 2L}) {
    const long delta = step * out.direction;
    // Two steps only where they are still better than staying (they may overshoot the goal).
    if (step == 2 && compareRatios(goalRatio(g.goal, out.assigned + delta), out.ratio) >= 0) break;
    x = out.assigned + delta;
    const bool fixed = g.hi && g.lo == *g.hi;
    if ((g.hi && x > *g.hi) || x < g.lo)
      out.limits.push_back({0, static_cast<int>(delta),
                            fixed      ? "fixed at " + std::to_string(g.lo)
                            : x < g.lo ? "lower bound " + std::to_string(g.lo)
                                       : "upper bound " + std::to_string(*g.hi)});
    for (const ConstraintRow* row : rows)
      if (std::string why = broken(*row, moved, delta); !why.empty())
        out.limits.push_back({row->id, static_cast<int>(delta), std::move(why)});
  }
  return out;
}

std::string CurveLimits::text(const ConstraintSystem& system) const {
  std::ostringstream s;
  s << displayName(EntityKind::Curve, curve) << ": " << plural(assigned) << " for goal " << goal
    << " (f " << ratio << ")";
  if (direction == 0) {
    s << "; at its best count";
    return s.str();
  }
  s << "; " << (direction > 0 ? "more" : "fewer") << " would be better";
  if (limits.empty()) s << ", and nothing holds it (the answer is not optimal)";
  int shown = 0;
  for (const CurveLimit& l : limits) {
    if (l.step != shown) {
      s << "\n  " << plural(assigned + l.step) << " would break:";
      shown = l.step;
    }
    s << "\n    " << (l.row ? system.row(l.row).text : displayName(EntityKind::Curve, curve))
      << " (" << l.why << ")";
  }
  return s.str();
}

}  // namespace iastudio
