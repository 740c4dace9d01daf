#pragma once
// Private: the deletion filter (Chinneck & Dravnieks) that turns an infeasible set of
// constraints into an irreducible one. Each member is dropped in turn, last first, when the rest
// stays infeasible without it; what is left is infeasible and every member of it is needed.
// The oracle decides; an oracle that cannot decide must answer "feasible" (false), so the member
// is kept and what is returned is always infeasible.

#include <functional>
#include <vector>

namespace iastudio {

/// `stillInfeasible(subset)` answers whether `subset` of the members has no solution.
/// `keepGoing()` lets a deadline stop the filter early; members not yet tested are kept.
template <class T>
[[nodiscard]] std::vector<T> deletionFilter(
    std::vector<T> members, const std::function<bool(const std::vector<T>&)>& stillInfeasible,
    const std::function<bool()>& keepGoing = [] { return true; }) {
  for (size_t i = members.size(); i-- > 0 && keepGoing();) {
    std::vector<T> without = members;
    without.erase(without.begin() + static_cast<long>(i));
    if (stillInfeasible(without)) members = std::move(without);
  }
  return members;
}

}  // namespace iastudio
