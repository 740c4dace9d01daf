#include "solve/level_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "iastudio/ratio.h"
#include "solve/domain_propagation.h"
#include "solve/equality_elimination.h"
#include "solve/feasibility_dive.h"
#include "solve/goal_ratios.h"
#include "solve/lp_feasibility.h"
#include "solve/ratio_entries.h"

namespace iastudio {

namespace {

// lp_solve decides a box the dive could not within this fraction of the time left.
constexpr int kLpShare = 8;
constexpr int kLpMilliseconds = 200;

using Entry = RatioEntry;

enum class Check { Found, None, Unknown };

class LevelSearch {
 public:
  LevelSearch(const SearchProblem& p, const std::vector<long>& start,
              const LevelSearchLimits& limits, LevelSearchState* stopped)
      : p_(p),
        stopped_(stopped),
        limits_(limits),
        reduced_(eliminateEqualities(p)),
        prop_(reduced_.problem),
        x_(start) {
    entries_ = ratioEntries(p);
    entriesOf_.resize(p.vars.size());
    for (const SearchVariable& v : p.vars) domain_.push_back({v.lo, v.hi});
    for (size_t e = 0; e < entries_.size(); ++e)
      entriesOf_[static_cast<size_t>(entries_[e].var)].push_back(static_cast<int>(e));
    least_.assign(entries_.size(), 0);
    forced_.assign(entries_.size(), 0);
    witnessed_.assign(entries_.size(), 0);
    prop_.queueAll();
    (void)prop_.propagate();
  }

  SearchResult run() {
    SearchResult out;
    out.status = SearchStatus::Stopped;
    if (reduced_.infeasible || !satisfies(p_, x_)) return finish(out);
    std::vector<int> open(entries_.size());
    for (size_t e = 0; e < open.size(); ++e) open[e] = static_cast<int>(e);
    while (!open.empty()) {
      if (limits_.limits.stop()) return finish(out);
      // The level: the least t such that some point keeps every open entry at or under t. An
      // entry at its least ratio in its settled domain is there in every point: t is proved.
      double t = top(open), floor = 1;
      // Every point as good as the current one keeps the open entries at or under t.
      narrow(open, t);
      for (int e : open)
        if (compareRatios(ratio(e, x_), t) == 0) floor = std::max(floor, leastRatio(e));
      bool bisect = true;
      for (;;) {
        if (compareRatios(floor, t) >= 0) break;  // nothing lies between: t is proved
        const double strict = below(t);
        if (bisect && !std::isinf(t) && t > floor * kBisectAbove) {
          double least = 1;  // the floor of every open entry, not only those at t
          for (int e : open) least = std::max(least, leastRatio(e));
          floor = std::max(floor, least);
          if (compareRatios(floor, t) >= 0) break;
        }
        const double cap =
            bisect && !std::isinf(t) && t > floor * kBisectAbove ? std::sqrt(floor * t) : strict;
        const Check c = check(under(open, cap), {});
        if (c == Check::Found) {
          // A point under the cap lowers t, unless ratios beyond what a domain bound can hold
          // (goals near 2^50) blur the cap: then stop rather than go round.
          const double lowered = top(open);
          if (compareRatios(lowered, t) >= 0 || limits_.limits.stop()) return finish(out);
          t = lowered;
          narrow(open, t);
          continue;
        }
        if (c == Check::Unknown) {
          // An undecided cap between the floor and t proves nothing: go on below t only.
          if (cap != strict) {
            bisect = false;
            continue;
          }
          return fallback(out);
        }
        floor = std::max(floor, cap);
        if (cap == strict) break;
      }
      // Which entries at t are forced to stay there: those whose least ratio is t at once, the
      // others by trying each alone below t, every open entry at or under t.
      std::vector<int> at, trying;
      for (int e : open)
        if (compareRatios(ratio(e, x_), t) == 0) at.push_back(e);
      for (int e : at)
        if (compareRatios(leastRatio(e), t) < 0) trying.push_back(e);
      // Flags per entry, kept between levels and reset for the entries at t only: a level
      // costs what its open entries do, not what the whole vector does.
      std::vector<char>& forced = forced_;
      std::vector<char>& witnessed = witnessed_;
      for (int e : at) forced[static_cast<size_t>(e)] = 1;
      if (!trying.empty()) {
        size_t freed = 0;
        for (int e : trying) {
          if (witnessed[static_cast<size_t>(e)]) continue;
          const std::vector<long> keep = x_;
          const Check c = check(domain_, {{e, below(t)}});
          if (c == Check::Unknown) return fallback(out);
          if (c == Check::None) continue;
          for (int o : trying)
            if (compareRatios(ratio(o, x_), t) < 0) witnessed[static_cast<size_t>(o)] = 1;
          x_ = keep;  // a witness only: not necessarily better
        }
        for (int e : trying)
          if (witnessed[static_cast<size_t>(e)]) {
            forced[static_cast<size_t>(e)] = 0, ++freed;
            witnessed[static_cast<size_t>(e)] = 0;
          }
        if (freed > 0) {
          // Every entry that is not forced below t at once?
          std::vector<std::pair<int, double>> caps;
          for (int e : open)
            if (!forced[static_cast<size_t>(e)]) caps.push_back({e, below(t)});
          const Check c = check(domain_, caps);
          if (c != Check::Found) return fallback(out);
        }
        // A forced entry always exists when the level is proved; none would mean no progress.
        if (freed == at.size()) return fallback(out);
      }
      // The forced entries stay at t for good; every other open entry is below t in the point,
      // and every later level caps it lower still.
      std::vector<int> still;
      for (int e : open)
        if (forced[static_cast<size_t>(e)])
          settle(e, t), ++settledEntries_;
        else
          still.push_back(e);
      for (int e : at) forced[static_cast<size_t>(e)] = 0;
      open = std::move(still);
    }
    out.status = SearchStatus::Optimal;
    return finish(out);
  }

 private:
  static double below(double t) { return belowLevel(t); }
  double ratio(int e, const std::vector<long>& x) const {
    const Entry& en = entries_[static_cast<size_t>(e)];
    const GoalMember& m = en.alone.goals[0];
    return goalRatio(m.goal, m.scale * x[static_cast<size_t>(en.var)] + m.offset);
  }
  double top(const std::vector<int>& open) const {
    double t = 1;
    for (int e : open) t = std::max(t, ratio(e, x_));
    return t;
  }
  /// The entry's least ratio over its variable's settled domain (cached: settling a variable
  /// forgets its entries').
  double leastRatio(int e) {
    double& cached = least_[static_cast<size_t>(e)];
    if (cached > 0) return cached;
    const Entry& en = entries_[static_cast<size_t>(e)];
    const auto [lo, hi] = domain_[static_cast<size_t>(en.var)];
    const long b = bestValue(en.alone, lo, hi, p_.vars[static_cast<size_t>(en.var)].parity);
    return cached = maxRatio(en.alone, b);
  }
  /// The entry's largest ratio at either end of a variable's domain: above a cap, the cap
  /// narrows the domain (two ratios are far cheaper than the values under a cap).
  double widest(int e, const std::pair<long, long>& d) const {
    const GoalMember& m = entries_[static_cast<size_t>(e)].alone.goals[0];
    return std::max(goalRatio(m.goal, m.scale * d.first + m.offset),
                    goalRatio(m.goal, m.scale * d.second + m.offset));
  }
  /// The settled domains with every one of these entries at or under the cap.
  std::vector<std::pair<long, long>> under(const std::vector<int>& entries, double cap) const {
    std::vector<std::pair<long, long>> d = domain_;
    for (int e : entries)
      if (widest(e, d[static_cast<size_t>(entries_[static_cast<size_t>(e)].var)]) > cap)
        intersect(d, e, cap);
    return d;
  }
  /// Settles "at or under the cap" for these entries, for good.
  void narrow(const std::vector<int>& entries, double cap) {
    changed_.clear();
    for (int e : entries) {
      const int v = entries_[static_cast<size_t>(e)].var;
      if (widest(e, domain_[static_cast<size_t>(v)]) <= cap) continue;
      intersect(domain_, e, cap);
      changed_.push_back(v);
    }
    for (int v : changed_) {
      for (int o : entriesOf_[static_cast<size_t>(v)]) least_[static_cast<size_t>(o)] = 0;
      const auto& d = domain_[static_cast<size_t>(v)];
      (void)prop_.restrict(v, d.first, d.second);  // the current point keeps it: cannot fail
    }
    if (!changed_.empty()) (void)prop_.propagate();
  }
  void intersect(std::vector<std::pair<long, long>>& d, int e, double cap) const {
    const Entry& en = entries_[static_cast<size_t>(e)];
    auto& dv = d[static_cast<size_t>(en.var)];
    const auto [lo, hi] = valuesUnderCap(en.alone, cap);
    dv.first = std::max(dv.first, lo), dv.second = std::min(dv.second, hi);
  }
  /// Narrows the kept propagator to these domains (false: propagation refutes them).
  bool constrain(const std::vector<std::pair<long, long>>& d) {
    bool open = true;
    for (size_t k = 0; k < d.size() && open; ++k)
      open = prop_.restrict(static_cast<int>(k), d[k].first, d[k].second);
    return open && prop_.propagate();
  }
  void settle(int e, double cap) {
    const Entry& en = entries_[static_cast<size_t>(e)];
    intersect(domain_, e, cap);
    const auto& d = domain_[static_cast<size_t>(en.var)];
    for (int o : entriesOf_[static_cast<size_t>(en.var)]) least_[static_cast<size_t>(o)] = 0;
    // For good: every later box lies inside the settled levels (the current point keeps them,
    // so neither can fail; a stalled propagation only leaves bounds looser).
    if (prop_.restrict(en.var, d.first, d.second)) (void)prop_.propagate();
  }

  /// A point of the problem within domains `base` and these caps, found from the current point
  /// outward (its values are the dive's first tries); Found replaces the current point.
  Check check(const std::vector<std::pair<long, long>>& base,
              const std::vector<std::pair<int, double>>& caps) {
    std::vector<std::pair<long, long>> d = base;
    for (const auto& [e, cap] : caps) intersect(d, e, cap);
    for (const auto& [lo, hi] : d)
      if (lo > hi) return Check::None;
    // Most boxes are refuted by propagation alone: try that on the kept propagator before
    // setting up a dive (which propagates every row from scratch).
    const size_t mark = prop_.mark();
    const bool open = constrain(d);
    prop_.undo(mark);
    if (!open) return Check::None;
    std::vector<SearchVariable>& vars = reduced_.problem.vars;
    for (size_t k = 0; k < d.size(); ++k) vars[k].lo = d[k].first, vars[k].hi = d[k].second;
    SearchLimits limits = limits_.limits;
    limits.nodes = limits_.nodesPerCheck;
    const std::vector<long> hints = extendPoint(p_, x_);
    const SearchResult r = feasibilityDive(reduced_, INFINITY, limits, &hints);
    for (size_t k = 0; k < d.size(); ++k) vars[k].lo = p_.vars[k].lo, vars[k].hi = p_.vars[k].hi;
    nodes_ += r.nodes;
    if (r.best && satisfies(p_, *r.best)) {
      x_ = *r.best;
      return Check::Found;
    }
    if (r.status == SearchStatus::Infeasible) return Check::None;
    if (p_.vars.size() > limits_.lpVariables) return Check::Unknown;
    // The dive could not decide: lp_solve's branch and bound, complete, and bounded by the
    // relaxation, which sees combinations of rows that propagation does not.
    SearchProblem boxed = p_;
    for (size_t k = 0; k < d.size(); ++k)
      boxed.vars[k].lo = d[k].first, boxed.vars[k].hi = d[k].second;
    SearchLimits lpLimits = limits_.limits;
    const auto now = SolveClock::now();
    if (lpLimits.deadline > now)
      lpLimits.deadline = std::min(now + (lpLimits.deadline - now) / kLpShare,
                                   now + std::chrono::milliseconds(kLpMilliseconds));
    const LpPoint lp = lpSolvePoint(boxed, lpLimits, true);
    if (lp.provedInfeasible) return Check::None;
    if (lp.x && satisfies(boxed, *lp.x)) {
      x_ = *lp.x;
      return Check::Found;
    }
    return Check::Unknown;
  }

  /// The branch and bound inside the settled domains, where narrow() already keeps the open
  /// entries at or under the current level: every point as good as the current one lies there.
  SearchResult fallback(SearchResult& out) {
    SearchProblem q = p_;
    for (size_t k = 0; k < q.vars.size(); ++k)
      q.vars[k].lo = domain_[k].first, q.vars[k].hi = domain_[k].second;
    SearchLimits limits = limits_.limits;
    limits.nodes = limits_.fallbackNodes;
    const SearchResult r = lexicographicSearch(q, limits, &x_);
    nodes_ += r.nodes;
    if (r.best && satisfies(p_, *r.best)) x_ = *r.best;
    out.status = r.status == SearchStatus::Optimal ? SearchStatus::Optimal : SearchStatus::Stopped;
    return finish(out);
  }

  SearchResult finish(SearchResult& out, const std::vector<long>* point = nullptr) {
    if (point) x_ = *point;
    if (stopped_) stopped_->domains = domain_, stopped_->settledEntries = settledEntries_;
    out.improved = compareRatioVectors(problemRatios(p_, x_), problemRatios(p_, start())) < 0;
    out.best = out.improved ? x_ : start();
    out.nodes = nodes_;
    return out;
  }
  const std::vector<long>& start() const { return start_; }

  const SearchProblem& p_;
  LevelSearchState* stopped_;
  const LevelSearchLimits& limits_;
  Eliminated reduced_;
  Propagator prop_;  ///< over reduced_, at the settled levels
  std::vector<long> x_;
  const std::vector<long> start_ = x_;
  std::vector<Entry> entries_;
  std::vector<std::vector<int>> entriesOf_;    ///< per variable: its entries
  std::vector<double> least_;                  ///< per entry: leastRatio, 0 when not known
  std::vector<int> changed_;                   ///< narrow()'s scratch
  std::vector<char> forced_, witnessed_;       ///< per entry: run()'s flags, all 0 between levels
  std::vector<std::pair<long, long>> domain_;  ///< per variable: its bounds and settled caps
  size_t settledEntries_ = 0;  ///< entries settled at their level (forced), from the top
  long nodes_ = 0;
};

}  // namespace

SearchResult levelSearch(const SearchProblem& problem, const std::vector<long>& start,
                         const LevelSearchLimits& limits, LevelSearchState* stopped) {
  return LevelSearch(problem, start, limits, stopped).run();
}

}  // namespace iastudio
