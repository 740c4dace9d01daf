#include "solve/neighbourhood_search.h"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

#include "solve/equality_elimination.h"
#include "solve/goal_ratios.h"
#include "solve/lexicographic_search.h"

namespace iastudio {

namespace {

// Free variables set loose per neighbourhood. Growing through 1, 3 and 8 first
// found the same points 1.3-1.6x slower (assembly-60x4, 120x6, perturbed pave1_AA: of 90 moves,
// 33 came from the smaller sets, each of which the exact search of the larger set also finds,
// and 3,700 of 4,900 attempts were the smaller sets failing); 50 free variables ran past 20 s.
constexpr size_t kFreeVariables = 20;
constexpr size_t kFromLongRow = 3;  // from a longer row, the free members with most room
constexpr size_t kShortRow = 8;
constexpr long kNodesPerAttempt = 4000;
// Turns at least for variables passed over at their own best value (see run()).
constexpr long kPassedOverAttempts = 50;
// Neighbourhoods in a row with no move before the caller's stall check runs. Most of the
// search's time goes into showing that no neighbourhood improves the last point (assembly-30x3:
// 195 attempts for 8 moves), where an exact proof from that point takes a few milliseconds.
constexpr long kStallAttempts = 12;

/// Works on the equalities eliminated (equality_elimination.h): a neighbourhood is a set of free
/// variables with every dependent variable they define, so each move is a combination of
/// null-space directions and keeps every equality by construction.
class Improver {
 public:
  Improver(const SearchProblem& p, std::vector<long>& x, const SearchLimits& limits,
           const StallCheck& onStall)
      : onStall_(onStall),
        e_(eliminateEqualities(p, false)),
        p_(e_.problem),
        point_(x),
        x_(extendPoint(p, x)),
        limits_(limits),
        rowsOf_(p_.vars.size()),
        activity_(e_.problem.rows.size(), 0),
        stuck_(p_.vars.size(), 0),
        mark_(p_.vars.size(), -1) {
    const auto& rows = e_.problem.rows;
    for (size_t r = 0; r < rows.size(); ++r)
      for (const auto& [v, a] : rows[r].terms) {
        rowsOf_[static_cast<size_t>(v)].push_back(static_cast<int>(r));
        activity_[r] += static_cast<__int128>(a) * x_[static_cast<size_t>(v)];
      }
  }

  NeighbourhoodStats run() {
    if (e_.infeasible) return stats_;
    for (size_t k = 0; k < p_.vars.size(); ++k) push(static_cast<int>(k));
    drain();
    // Variables at their own best were passed over: a neighbourhood around one can still lower
    // the ratios of the others in it. The worst of them get a turn, within half the attempts
    // the first phase made (deterministic, unlike a share of the time).
    std::vector<std::pair<double, int>> passed;
    for (size_t k = 0; k < p_.vars.size(); ++k) {
      const int v = static_cast<int>(k);
      if (!p_.vars[k].goals.empty() && atOwnBest(v) && ratio(v) > 1 + 1e-12)
        passed.push_back({ratio(v), v});
    }
    std::sort(passed.begin(), passed.end(), std::greater<>());
    long budget = std::max(kPassedOverAttempts, stats_.attempts / 2);
    for (const auto& [f, v] : passed) {
      if (budget-- <= 0 || limits_.stop() || proved_) break;
      if (!atOwnBest(v)) continue;  // moved meanwhile: the first phase's rules hold for it
      ++stats_.attempts;
      if (attempt(v)) drain();
    }
    std::copy(x_.begin(), x_.begin() + static_cast<long>(point_.size()), point_.begin());
    return stats_;
  }

 private:
  /// The worst variable first, each one's neighbourhood until none improves; variables at their
  /// own best value are passed over (no move lowers their ratio, and most variables of a paved
  /// part's first point are at their best: 629 neighbourhoods instead of 1,209 on a 734-variable
  /// part).
  void drain() {
    while (!heap_.empty()) {
      if (limits_.stop() || proved_) break;
      const auto [f, v] = heap_.top();
      heap_.pop();
      if (f != ratio(v) || stuck_[static_cast<size_t>(v)]) continue;  // stale entry
      if (atOwnBest(v)) {
        stuck_[static_cast<size_t>(v)] = 1;
        continue;
      }
      ++stats_.attempts;
      if (!attempt(v)) stuck_[static_cast<size_t>(v)] = 1;
      push(v);
    }
  }
  /// One neighbourhood around v; after a run of them with no move (and a move since the last
  /// check), the caller's stall check.
  bool attempt(int v) {
    if (tryNeighbourhood(v, kFreeVariables)) {
      failures_ = 0;
      movedSinceCheck_ = true;
      return true;
    }
    if (++failures_ >= kStallAttempts && movedSinceCheck_ && onStall_) {
      failures_ = 0;
      movedSinceCheck_ = false;
      std::copy(x_.begin(), x_.begin() + static_cast<long>(point_.size()), point_.begin());
      proved_ = onStall_(point_);
    }
    return false;
  }
  [[nodiscard]] bool isFree(int v) const { return !e_.dependent[static_cast<size_t>(v)]; }
  /// Whether v is at its best value for its goals within its own domain.
  [[nodiscard]] bool atOwnBest(int v) const {
    const SearchVariable& var = p_.vars[static_cast<size_t>(v)];
    return x_[static_cast<size_t>(v)] == bestValue(var, var.lo, var.hi, var.parity);
  }
  double ratio(int v) const {
    return maxRatio(p_.vars[static_cast<size_t>(v)], x_[static_cast<size_t>(v)]);
  }
  void push(int v) {
    if (p_.vars[static_cast<size_t>(v)].goals.empty() || stuck_[static_cast<size_t>(v)]) return;
    const double f = ratio(v);
    if (f > 1 + 1e-12) heap_.push({f, v});
  }

  /// Free variables breadth first from those that move v, at most `size` of them; then every
  /// dependent they define. Returns the sub-problem's variables (free first).
  std::vector<int> neighbourhood(int v, size_t size) {
    std::vector<int> free;
    auto add = [&](int w) {
      if (mark_[static_cast<size_t>(w)] >= 0 || free.size() >= size) return;
      mark_[static_cast<size_t>(w)] = 0;
      free.push_back(w);
    };
    if (isFree(v)) {
      add(v);
    } else {
      for (int r : rowsOf_[static_cast<size_t>(v)])
        for (const auto& [w, a] : e_.problem.rows[static_cast<size_t>(r)].terms)
          if (isFree(w)) add(w);
    }
    for (size_t i = 0; i < free.size() && free.size() < size; ++i) {
      for (int r : rowsOf_[static_cast<size_t>(free[i])]) {
        const auto& terms = e_.problem.rows[static_cast<size_t>(r)].terms;
        std::vector<int> candidates;
        for (const auto& [w, a] : terms)
          if (isFree(w) && mark_[static_cast<size_t>(w)] < 0) candidates.push_back(w);
        if (terms.size() > kShortRow && candidates.size() > kFromLongRow) {
          std::partial_sort(candidates.begin(), candidates.begin() + kFromLongRow, candidates.end(),
                            [&](int a, int b) { return ratio(a) < ratio(b); });
          candidates.resize(kFromLongRow);
        }
        for (int w : candidates) add(w);
        if (free.size() >= size) break;
      }
    }
    std::vector<int> set = free;
    for (int f : free)
      for (int r : rowsOf_[static_cast<size_t>(f)])
        for (const auto& [w, a] : e_.problem.rows[static_cast<size_t>(r)].terms)
          if (!isFree(w) && mark_[static_cast<size_t>(w)] < 0) {
            mark_[static_cast<size_t>(w)] = 0;
            set.push_back(w);
          }
    for (size_t i = 0; i < set.size(); ++i)
      mark_[static_cast<size_t>(set[i])] = static_cast<int>(i);
    return set;
  }

  bool tryNeighbourhood(int v, size_t size) {
    const std::vector<int> set = neighbourhood(v, size);
    // The neighbourhood is in eliminated form already: each dependent in it appears in its
    // defining row only, over free variables of the neighbourhood.
    Eliminated reduced;
    SearchProblem& sub = reduced.problem;
    std::vector<long> current;
    for (int w : set) {
      sub.vars.push_back(p_.vars[static_cast<size_t>(w)]);
      reduced.dependent.push_back(e_.dependent[static_cast<size_t>(w)]);
      current.push_back(x_[static_cast<size_t>(w)]);
    }
    reduced.originalVariables = set.size();
    std::vector<int> touched;
    for (int w : set)
      for (int r : rowsOf_[static_cast<size_t>(w)]) touched.push_back(r);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (int r : touched) {
      const SearchRow& row = e_.problem.rows[static_cast<size_t>(r)];
      SearchRow out;
      __int128 fixedPart = activity_[static_cast<size_t>(r)];
      for (const auto& [w, a] : row.terms) {
        const int local = mark_[static_cast<size_t>(w)];
        if (local < 0) continue;
        out.terms.push_back({local, a});
        fixedPart -= static_cast<__int128>(a) * x_[static_cast<size_t>(w)];
      }
      out.lo = row.lo <= -kOpenRow ? -kOpenRow : static_cast<long>(row.lo - fixedPart);
      out.hi = row.hi >= kOpenRow ? kOpenRow : static_cast<long>(row.hi - fixedPart);
      out.even = row.even;
      out.residue = row.even ? row.residue ^ static_cast<int>(fixedPart & 1) : 0;
      sub.rows.push_back(std::move(out));
    }
    for (int w : set) mark_[static_cast<size_t>(w)] = -1;
    SearchLimits limits = limits_;
    limits.nodes = kNodesPerAttempt;
    const SearchResult r = lexicographicSearch(std::move(reduced), limits, &current);
    if (!r.improved || !r.best) return false;
    for (size_t i = 0; i < set.size(); ++i) {
      const int w = set[i];
      const long before = x_[static_cast<size_t>(w)], after = (*r.best)[i];
      if (before == after) continue;
      x_[static_cast<size_t>(w)] = after;
      for (int row : rowsOf_[static_cast<size_t>(w)]) {
        for (const auto& [u, a] : e_.problem.rows[static_cast<size_t>(row)].terms) {
          if (u == w)
            activity_[static_cast<size_t>(row)] += static_cast<__int128>(a) * (after - before);
          if (stuck_[static_cast<size_t>(u)]) stuck_[static_cast<size_t>(u)] = 0, push(u);
        }
      }
      push(w);
    }
    ++stats_.moves;
    return true;
  }

  const StallCheck& onStall_;
  long failures_ = 0;            // neighbourhoods in a row with no move
  bool movedSinceCheck_ = true;  // the bisection's point was never checked here
  bool proved_ = false;          // the stall check proved the point optimal
  const Eliminated e_;
  const SearchProblem& p_;  ///< the eliminated problem: its variables are the original ones, then
                            ///< one per parity row
  std::vector<long>& point_;
  std::vector<long> x_;
  const SearchLimits& limits_;
  std::vector<std::vector<int>> rowsOf_;  ///< per variable: the eliminated rows holding it
  std::vector<__int128> activity_;
  std::vector<char> stuck_;
  std::vector<int> mark_;  ///< per variable: its index in the neighbourhood being built, or -1
  std::priority_queue<std::pair<double, int>> heap_;
  NeighbourhoodStats stats_;
};

}  // namespace

NeighbourhoodStats improveByNeighbourhoods(const SearchProblem& problem, std::vector<long>& x,
                                           const SearchLimits& limits, const StallCheck& onStall) {
  return Improver(problem, x, limits, onStall).run();
}

}  // namespace iastudio
