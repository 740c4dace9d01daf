#include "solve/goalless_bounds.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace iastudio {

namespace {

using Wide = __int128;
constexpr Wide kOpen = static_cast<Wide>(1) << 100;  // beyond any need: none found yet

// How far past the largest need a goal-less variable's new bound goes: any margin of 1 or more
// keeps an optimum, and a wide one keeps the variable from looking tight to the dives, which
// branch on the narrowest domains first. Measured on four random problems the bound changes:
// margin 1 (or 4) lost random-unit-anywhere-300-1044's proof (0.7 s -> 3.7 s unproved), 16 lost
// random-unit-local-1000-1011's (0.66 s -> 2.8 s unproved), 64 lost neither.
constexpr Wide kGoallessCapMargin = 64;

}  // namespace

size_t capGoallessColumns(SearchProblem& p) {
  std::vector<std::vector<std::pair<size_t, long>>> rowsOf(p.vars.size());
  for (size_t r = 0; r < p.rows.size(); ++r)
    for (const auto& [j, a] : p.rows[r].terms) rowsOf[static_cast<size_t>(j)].push_back({r, a});
  const auto openRow = [](long b) { return b <= -kOpenRow || b >= kOpenRow; };
  size_t capped = 0;
  for (size_t v = 0; v < p.vars.size(); ++v) {
    SearchVariable& var = p.vars[v];
    if (!var.goals.empty() || rowsOf[v].empty()) continue;
    for (const int dir : {1, -1}) {  // dir * x only helps its rows upward
      if (!isUnbounded(dir > 0 ? var.hi : var.lo)) continue;
      Wide cap =
          isUnbounded(dir > 0 ? var.lo : var.hi) ? -kOpen : dir * Wide{dir > 0 ? var.lo : var.hi};
      bool helps = true;
      for (const auto& [r, coefficient] : rowsOf[v]) {
        const SearchRow& row = p.rows[r];
        const long a = dir * coefficient;  // x' = dir * x
        // In ">=" form: s * sum >= bound, with s the sign of x's coefficient there.
        const long side = a > 0 ? row.hi : row.lo;
        if (!openRow(side)) {
          helps = false;
          break;
        }
        const long bound = a > 0 ? row.lo : row.hi;
        if (openRow(bound)) continue;
        const int sign = a > 0 ? 1 : -1;
        Wide least = 0;  // of s * (the rest of the sum)
        for (const auto& [k, b] : row.terms) {
          if (static_cast<size_t>(k) == v) continue;
          const SearchVariable& u = p.vars[static_cast<size_t>(k)];
          const long at = sign * b > 0 ? u.lo : u.hi;
          if (isUnbounded(at)) {
            helps = false;
            break;
          }
          least += static_cast<Wide>(sign) * b * at;
        }
        if (!helps) break;
        const Wide need = sign * Wide{bound} - least;  // |a| x' >= need
        const Wide magnitude = a > 0 ? a : -a;
        const Wide q = need / magnitude;
        cap = std::max(cap, q * magnitude < need ? q + 1 : q);
      }
      if (!helps || cap <= -kOpen) continue;
      cap += kGoallessCapMargin;
      if (cap >= kNoBound) continue;
      if (dir > 0)
        var.hi = static_cast<long>(cap);
      else
        var.lo = static_cast<long>(-cap);
      ++capped;
      break;
    }
  }
  return capped;
}

}  // namespace iastudio
