// The level method with each level's count kept as a row (counted_levels.h says why).

#include "solve/counted_levels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <tuple>
#include <utility>

#include "iastudio/ratio.h"
#include "solve/equality_elimination.h"
#include "solve/feasibility_dive.h"
#include "solve/goal_ratios.h"
#include "solve/lp_feasibility.h"
#include "solve/ratio_entries.h"
#include "solve/solver_trace.h"

namespace iastudio {

namespace {

// "At most t": compareRatios' tolerance on the other side of belowLevel's.
constexpr double kAtMost = 1 + 2e-9;

using Entry = RatioEntry;

/// "At most `count` entries above `level`."
struct Level {
  double level;
  size_t count;
};

enum class Answer { Found, None, Unknown };

class CountedLevels {
 public:
  CountedLevels(const SearchProblem& p, const std::vector<long>& start,
                const CountedLevelLimits& limits, const LevelSearchState* from)
      : p_(p), limits_(limits), x_(start), start_(start) {
    for (const SearchVariable& v : p.vars) base_.push_back({v.lo, v.hi});
    if (from && from->domains.size() == base_.size()) {
      for (size_t k = 0; k < base_.size(); ++k)
        base_[k] = {std::max(base_[k].first, from->domains[k].first),
                    std::min(base_[k].second, from->domains[k].second)};
      settledFrom_ = from->settledEntries;
    }
    entries_ = ratioEntries(p);
  }

  SearchResult run() {
    SearchResult out;
    out.status = SearchStatus::Stopped;
    if (!satisfies(p_, x_)) return finish(out);
    size_t settled = settledFrom_;  // the proved prefix's length
    while (settled < entries_.size()) {
      if (limits_.limits.stop()) return finish(out);
      double u = valueAt(settled);
      if (compareRatios(u, 1) <= 0) break;  // the rest at ratio 1, which none can go below
      // The prefix's next value: the least t with a point keeping at most `settled` above it.
      double floor = floorAt(settled);
      // The strict question first: past the first levels the current point is nearly always
      // at the prefix's next value already, where one refuted question proves it and the
      // bisection's questions between the floor and u are all refuted too (Top.brep's part of
      // 256 variables: 65 questions, 4 points). Once a point is found below u, bisection.
      bool bisect = false;
      for (;;) {
        if (limits_.limits.stop()) return finish(out);
        if (compareRatios(floor, u) >= 0) break;  // nothing lies between: u is proved
        const double strict = below(u);
        const double cap =
            bisect && !std::isinf(u) && u > floor * kBisectAbove ? std::sqrt(floor * u) : strict;
        const Answer a = ask({cap, settled});
        if (a == Answer::Found) {
          u = valueAt(settled), bisect = true;
          continue;
        }
        if (a == Answer::Unknown) {
          if (cap != strict) {  // an undecided cap between the floor and u proves nothing
            bisect = false;
            continue;
          }
          return finish(out);
        }
        floor = std::max(floor, cap);  // every point keeps more than `settled` above the cap
        if (cap == strict) break;
      }
      levels_.push_back({u * kAtMost, settled});
      // Its count: as few entries at u as any point with the prefix allows.
      size_t at = countAtLeast(u) - settled;
      while (at > 1) {
        if (limits_.limits.stop()) return finish(out);
        const Answer a = ask({below(u), settled + at - 1});
        if (a == Answer::Unknown) return finish(out);
        if (a == Answer::None) break;
        at = countAtLeast(u) - settled;
      }
      levels_.push_back({below(u), settled + at});
      settled += at;
    }
    out.status = SearchStatus::Optimal;
    return finish(out);
  }

 private:
  static double below(double t) { return belowLevel(t); }
  [[nodiscard]] double ratio(const Entry& e, const std::vector<long>& x) const {
    const GoalMember& m = e.alone.goals[0];
    return goalRatio(m.goal, m.scale * x[static_cast<size_t>(e.var)] + m.offset);
  }
  [[nodiscard]] std::vector<double> ratios() const {
    std::vector<double> f;
    for (const Entry& e : entries_) f.push_back(ratio(e, x_));
    std::sort(f.begin(), f.end(), std::greater<>());
    return f;
  }
  [[nodiscard]] double valueAt(size_t rank) const { return ratios()[rank]; }
  [[nodiscard]] size_t countAtLeast(double u) const {
    size_t n = 0;
    for (const Entry& e : entries_) n += compareRatios(ratio(e, x_), u) >= 0;
    return n;
  }

  /// The part's domains with every entry under each level that allows none above it.
  [[nodiscard]] std::vector<std::pair<long, long>> domains(const Level* extra) const {
    std::vector<std::pair<long, long>> d = base_;
    auto apply = [&](const Level& l) {
      if (l.count > 0) return;
      for (const Entry& e : entries_) {
        auto& dv = d[static_cast<size_t>(e.var)];
        const auto [lo, hi] = valuesUnderCap(e.alone, l.level);
        dv.first = std::max(dv.first, lo), dv.second = std::min(dv.second, hi);
      }
    };
    for (const Level& l : levels_) apply(l);
    if (extra) apply(*extra);
    return d;
  }
  /// A lower bound on the value at `rank` of every point: each entry's least ratio over its
  /// domain, the rank-th largest of those.
  [[nodiscard]] double floorAt(size_t rank) const {
    const std::vector<std::pair<long, long>> d = domains(nullptr);
    std::vector<double> least;
    for (const Entry& e : entries_) {
      const auto [lo, hi] = d[static_cast<size_t>(e.var)];
      if (lo > hi) return 1;
      least.push_back(maxRatio(e.alone, bestValue(e.alone, lo, hi, -1)));
    }
    std::sort(least.begin(), least.end(), std::greater<>());
    return std::max(1.0, least[rank]);
  }

  /// Is there a point keeping every kept level and `extra`? Found replaces the current point.
  /// With IASTUDIO_SOLVER_TRACE=2 each question, its answer and time go to stderr.
  Answer ask(const Level& extra) {
    if (!traceQuestions_) return decide(extra);
    const auto started = SolveClock::now();
    const Answer a = decide(extra);
    std::fprintf(stderr, "    counted levels: at most %zu above %.6g: %s, %.4f s\n", extra.count,
                 extra.level,
                 a == Answer::Found  ? "point"
                 : a == Answer::None ? "refuted"
                                     : "undecided",
                 std::chrono::duration<double>(SolveClock::now() - started).count());
    return a;
  }
  Answer decide(const Level& extra) {
    SearchProblem q;
    q.vars = p_.vars;
    q.rows = p_.rows;
    const std::vector<std::pair<long, long>> d = domains(&extra);
    for (size_t k = 0; k < d.size(); ++k) {
      if (d[k].first > d[k].second) return Answer::None;
      q.vars[k].lo = d[k].first, q.vars[k].hi = d[k].second;
    }
    std::vector<long> hints = x_;
    auto count = [&](const Level& l) {
      if (l.count == 0) return true;
      // One indicator per variable and range under the level, weighted by the entries it
      // stands for (an equality class often carries several curves of one length).
      std::map<std::tuple<int, long, long>, size_t> shared;
      std::vector<std::pair<int, long>> indicators;  // (variable, weight)
      size_t above = 0, couldBe = 0;  // entries above the level at every value; that may be
      for (const Entry& e : entries_) {
        const long lo = q.vars[static_cast<size_t>(e.var)].lo;
        const long hi = q.vars[static_cast<size_t>(e.var)].hi;
        const auto [a, b] = valuesUnderCap(e.alone, l.level);
        if (a <= lo && hi <= b) continue;  // never above
        if (a > b || b < lo || a > hi) {
          ++above;
          continue;
        }
        ++couldBe;
        const auto [at, added] = shared.try_emplace({e.var, a, b}, indicators.size());
        if (!added) {
          ++indicators[at->second].second;
          continue;
        }
        const int y = static_cast<int>(q.vars.size());
        SearchVariable indicator;
        indicator.lo = 0, indicator.hi = 1;
        q.vars.push_back(indicator);
        const long value = x_[static_cast<size_t>(e.var)];
        hints.push_back(value < a || value > b ? 1 : 0);
        // y = 0 keeps the value in [a, b]; y = 1 lets it reach the domain's ends.
        if (a > lo) {
          SearchRow r;
          r.terms = {{e.var, 1}, {y, a - lo}};
          r.lo = a;
          q.rows.push_back(std::move(r));
        }
        if (b < hi) {
          SearchRow r;
          r.terms = {{e.var, 1}, {y, -(hi - b)}};
          r.hi = b;
          q.rows.push_back(std::move(r));
        }
        indicators.push_back({y, 1});
      }
      if (above > l.count) return false;
      if (above + couldBe <= l.count) return true;  // no point can break it
      SearchRow r;
      for (const auto& [y, weight] : indicators) r.terms.push_back({y, weight});
      r.hi = static_cast<long>(l.count - above);
      q.rows.push_back(std::move(r));
      return true;
    };
    // The first level bounds every entry, so the indicators' coefficients are finite.
    for (const SearchVariable& v : q.vars)
      if (!v.goals.empty() && (isUnbounded(v.lo) || isUnbounded(v.hi)) &&
          (extra.count > 0 || levels_.size() > 0))
        return Answer::Unknown;
    for (const Level& l : levels_)
      if (!count(l)) return Answer::None;
    if (!count(extra)) return Answer::None;
    // A complete dive first (strong on domain caps, and it refutes most counts), then
    // lp_solve, whose relaxation sums the indicators where propagation sees each row alone.
    const Answer a = dive(q, hints);
    if (a != Answer::Unknown) return a;
    if (q.vars.size() > limits_.lpVariables || limits_.limits.stop()) return Answer::Unknown;
    SearchLimits lpLimits = limits_.limits;
    lpLimits.deadline = std::min(
        lpLimits.deadline, SolveClock::now() + std::chrono::milliseconds(limits_.lpMilliseconds));
    const LpPoint lp = lpSolvePoint(q, lpLimits, true);
    if (lp.provedInfeasible) return Answer::None;
    if (lp.x && satisfies(q, *lp.x)) return take(*lp.x);
    return Answer::Unknown;
  }
  Answer dive(const SearchProblem& q, const std::vector<long>& hints) {
    const Eliminated reduced = eliminateEqualities(q);
    if (reduced.infeasible) return Answer::None;
    SearchLimits limits = limits_.limits;
    limits.nodes = limits_.nodesPerCheck;
    // Nodes are dearer with many indicators: a question's dive also ends at its own time.
    limits.deadline = std::min(
        limits.deadline, SolveClock::now() + std::chrono::milliseconds(limits_.diveMilliseconds));
    const std::vector<long> extended = extendPoint(q, hints);
    const SearchResult r = feasibilityDive(reduced, INFINITY, limits, &extended);
    nodes_ += r.nodes;
    if (r.best && satisfies(q, *r.best)) return take(*r.best);
    if (r.status == SearchStatus::Infeasible) return Answer::None;
    return Answer::Unknown;
  }
  Answer take(const std::vector<long>& point) {
    std::vector<long> x(point.begin(), point.begin() + static_cast<long>(p_.vars.size()));
    if (!satisfies(p_, x)) return Answer::Unknown;
    x_ = std::move(x);
    return Answer::Found;
  }

  SearchResult finish(SearchResult& out) {
    out.improved = compareRatioVectors(problemRatios(p_, x_), problemRatios(p_, start_)) < 0;
    out.best = out.improved ? x_ : start_;
    out.nodes = nodes_;
    return out;
  }

  const SearchProblem& p_;
  const CountedLevelLimits& limits_;
  std::vector<long> x_;
  const std::vector<long> start_;
  std::vector<Entry> entries_;
  std::vector<Level> levels_;                ///< the proved prefix, as rows
  std::vector<std::pair<long, long>> base_;  ///< the domains: bounds, and the level method's
  size_t settledFrom_ = 0;                   ///< the prefix those domains settle
  long nodes_ = 0;
  const bool traceQuestions_ = solverTraceLevel() >= 2;
};

}  // namespace

SearchResult countedLevelSearch(const SearchProblem& problem, const std::vector<long>& start,
                                const CountedLevelLimits& limits, const LevelSearchState* from) {
  return CountedLevels(problem, start, limits, from).run();
}

}  // namespace iastudio
