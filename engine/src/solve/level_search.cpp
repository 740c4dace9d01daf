#include "solve/level_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <utility>

#include "iastudio/ratio.h"
#include "solve/domain_propagation.h"
#include "solve/equality_elimination.h"
#include "solve/feasibility_dive.h"
#include "solve/goal_ratios.h"
#include "solve/local_box_search.h"
#include "solve/lp_feasibility.h"
#include "solve/ratio_entries.h"
#include "solve/relaxation_dive.h"
#include "solve/relaxation_point.h"
#include "solve/solver_trace.h"

namespace iastudio {

namespace {

// Strong branching (strong_branching.h) decides a box the dive could not within this fraction
// of the time left; parts up to kLpEarlyVariables pause the dive after earlyNodes() for it
// (random-unit-anywhere-70-1031's part of 53 variables: each box took the dive's 20,000 nodes,
// 0.4 s, where lp_solve decided one in milliseconds; 6 s in all).
constexpr int kLpShare = 8;
constexpr int kLpMilliseconds = 200;
// Parts this large look for a box's point near the current one before the dive (random parts
// of about 800 variables: the 1,000-variable draws' median 0.37 -> 0.21 s); on parts of about
// 250 the dive is cheap and the other points it finds led further (one draw of 300 variables
// lost its proof with the search from 150 variables up).
constexpr size_t kLocalPointVariables = 500;
// The branch and bound where a level cannot be settled gets its full budget on parts up to this
// size, a tenth beyond: there it never finished (random, perturbed, real-file and assembly sets:
// 8 calls, none finished; assembly-120x6-2032's 2,561 variables: 2.5 s for its 20,000 nodes).
constexpr size_t kFullFallbackVariables = 1000;
constexpr size_t kLpEarlyVariables = 300;
constexpr long kLpEarlyNodes = 200;
constexpr std::chrono::milliseconds kLpEarlyLeast{20};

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
        local_(p),
        x_(start) {
    entries_ = ratioEntries(p);
    entriesOf_.resize(p.vars.size());
    for (const SearchVariable& v : p.vars) domain_.push_back({v.lo, v.hi});
    for (size_t e = 0; e < entries_.size(); ++e)
      entriesOf_[static_cast<size_t>(entries_[e].var)].push_back(static_cast<int>(e));
    least_.assign(entries_.size(), 0);
    withinCap_.assign(entries_.size(), INFINITY);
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
      bool again = false;  // the point changed without settling a level: start it afresh
      // The level: the least t such that some point keeps every open entry at or under t. An
      // entry at its least ratio in its settled domain is there in every point: t is proved.
      double t = level(open), floor = 1;
      // Every point as good as the current one keeps the open entries at or under t.
      narrow(open, t);
      for (int e : atLevel_) floor = std::max(floor, leastRatio(e));
      bool bisect = true;
      // The one entry at t tried alone below t before the strict box, and its answer.
      int alone = -1;
      Check aloneAnswer = Check::Unknown;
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
        if (cap == strict && alone < 0) {
          // One entry at t: its box alone below t (the others at or under t) holds the strict
          // box, so where it is empty both are and the entry is forced, in one check, not two.
          const int lone = atLevel_.size() == 1 ? atLevel_[0] : -1;
          if (lone >= 0) {
            const std::vector<long> keep = x_;
            // On the short budget of an unproved search: when it cannot decide, the strict box
            // (smaller) may, and the entry's own box gets its full budget later as before
            // (assembly-250x8: both undecided at 1.5 s each).
            quick_ = true;
            alone = lone, aloneAnswer = check(domain_, {{lone, strict}});
            quick_ = false;
            // Without proof an undecided box counts as empty, and so then does the strict box
            // inside it: the level stays, the entry forced, as the strict box and then the
            // entry's own would have left them (assembly-250x8: 0.8 s each).
            if (aloneAnswer == Check::Unknown && !proved_) break;
            if (aloneAnswer == Check::Unknown) alone = -1;
            if (aloneAnswer == Check::None) {
              floor = t;
              break;
            }
            if (aloneAnswer == Check::Found) {
              const double lowered = top(open);
              if (compareRatios(lowered, t) < 0) {              // a point of the strict box as well
                if (limits_.limits.stop()) return finish(out);  // as below
                alone = -1;
                t = level(open);
                narrow(open, t);
                continue;
              }
              x_ = keep;  // a witness that the entry can leave t, not a better point
            }
          }
        }
        const Check c = check(under(open, cap), {});
        if (c == Check::Found) {
          // A point under the cap lowers t, unless ratios beyond what a domain bound can hold
          // (goals near 2^50) blur the cap: then stop rather than go round.
          const double lowered = level(open);
          if (compareRatios(lowered, t) >= 0 || limits_.limits.stop()) return finish(out);
          t = lowered;
          narrow(open, t);
          alone = -1;
          continue;
        }
        if (c == Check::Unknown) {
          // An undecided cap between the floor and t proves nothing: go on below t only.
          if (cap != strict) {
            bisect = false;
            continue;
          }
          if (proved_) {
            if (giveUpProof()) return finish(SearchStatus::Optimal, out);
            again = true;
          }
          break;  // without proof: t is taken as the level
        }
        floor = std::max(floor, cap);
        if (cap == strict) break;
      }
      // Which entries at t are forced to stay there: those whose least ratio is t at once, the
      // others by trying each alone below t, every open entry at or under t. level() found
      // them at the current point: every path that changes the point without restoring it
      // scans it again, or starts the level afresh (again) with these flags set and cleared.
      const std::vector<int> at = atLevel_;
      std::vector<int> trying;
      for (int e : at)
        if (compareRatios(leastRatio(e), t) < 0) trying.push_back(e);
      // Flags per entry, kept between levels and reset for the entries at t only: a level
      // costs what its open entries do, not what the whole vector does.
      std::vector<char>& forced = forced_;
      std::vector<char>& witnessed = witnessed_;
      for (int e : at) forced[static_cast<size_t>(e)] = 1;
      if (again) {
        for (int e : at) forced[static_cast<size_t>(e)] = 0;
        continue;
      }
      if (!trying.empty()) {
        size_t freed = 0;
        for (int e : trying) {
          if (witnessed[static_cast<size_t>(e)]) continue;
          const bool answered = alone == e;  // before the strict box
          if (answered && aloneAnswer == Check::Found) {
            witnessed[static_cast<size_t>(e)] = 1;
            continue;
          }
          const std::vector<long> keep = x_;
          const Check c = answered ? aloneAnswer : check(domain_, {{e, below(t)}});
          if (c == Check::Unknown && proved_) {
            for (int o : trying) witnessed[static_cast<size_t>(o)] = 0;
            for (int o : at) forced[static_cast<size_t>(o)] = 0;
            if (giveUpProof()) return finish(SearchStatus::Optimal, out);
            again = true;
            break;
          }
          if (c != Check::Found) continue;  // without proof, undecided counts as forced
          for (int o : trying)
            if (compareRatios(ratio(o, x_), t) < 0) witnessed[static_cast<size_t>(o)] = 1;
          x_ = keep;  // a witness only: not necessarily better
        }
        if (again) continue;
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
          if (c != Check::Found && proved_) {
            for (int e : at) forced[static_cast<size_t>(e)] = 0;
            if (giveUpProof()) return finish(SearchStatus::Optimal, out);
            continue;
          }
          // Without proof, entries that could not all leave t together stay there.
          if (c != Check::Found)
            for (int e : at) forced[static_cast<size_t>(e)] = 1;
          else if (freed == at.size()) {
            // A forced entry always exists when the level is proved; without proof the point
            // found has every open entry below t: a better point, and the level starts again.
            for (int e : at) forced[static_cast<size_t>(e)] = 0;
            if (proved_ && giveUpProof()) return finish(SearchStatus::Optimal, out);
            continue;
          }
        }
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
    out.status = proved_ ? SearchStatus::Optimal : SearchStatus::Stopped;
    if (stopped_) stopped_->throughEveryLevel = !proved_;
    return finish(out);
  }

 private:
  static double below(double t) { return belowLevel(t); }
  double ratio(int e, const std::vector<long>& x) const {
    const Entry& en = entries_[static_cast<size_t>(e)];
    const GoalMember& m = en.alone.goals[0];
    return goalRatio(m.goal, m.scale * x[static_cast<size_t>(en.var)] + m.offset);
  }
  /// The largest ratio of the open entries at the current point, those at it in atLevel_ (one
  /// pass of ratios into ratios_, where a level's several scans of every open entry were most
  /// of the level search's own time on assembly-60x4's 745-variable part).
  double level(const std::vector<int>& open) {
    ratios_.resize(open.size());
    double t = 1;
    for (size_t k = 0; k < open.size(); ++k) t = std::max(t, ratios_[k] = ratio(open[k], x_));
    atLevel_.clear();
    for (size_t k = 0; k < open.size(); ++k)
      if (compareRatios(ratios_[k], t) == 0) atLevel_.push_back(open[k]);
    return t;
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
      if (withinCap_[static_cast<size_t>(e)] > cap &&
          widest(e, d[static_cast<size_t>(entries_[static_cast<size_t>(e)].var)]) > cap)
        intersect(d, e, cap);
    return d;
  }
  /// Settles "at or under the cap" for these entries, for good.
  void narrow(const std::vector<int>& entries, double cap) {
    changed_.clear();
    for (int e : entries) {
      // The settled domains only narrow: an entry already within a cap at or under this one
      // needs neither of its two end ratios worked out again.
      double& within = withinCap_[static_cast<size_t>(e)];
      if (within <= cap) continue;
      const int v = entries_[static_cast<size_t>(e)].var;
      if (const double w = widest(e, domain_[static_cast<size_t>(v)]); w <= cap) {
        within = w;
        continue;
      }
      intersect(domain_, e, cap);
      within = cap;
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
  /// outward (its values are the dive's first tries); Found replaces the current point. With
  /// IASTUDIO_SOLVER_TRACE=2 each box's answer, nodes and time go to stderr.
  Check check(const std::vector<std::pair<long, long>>& base,
              const std::vector<std::pair<int, double>>& caps) {
    if (!traceChecks_) return decide(base, caps);
    const auto started = SolveClock::now();
    const long nodes = nodes_;
    const Check c = decide(base, caps);
    std::fprintf(stderr, "    level search: box of %zu caps: %s by %s, %ld nodes, %.4f s%s\n",
                 caps.size(),
                 c == Check::Found  ? "point"
                 : c == Check::None ? "refuted"
                                    : "undecided",
                 decidedBy_, nodes_ - nodes,
                 std::chrono::duration<double>(SolveClock::now() - started).count(),
                 proved_ ? "" : " (unproved)");
    return c;
  }
  Check decide(const std::vector<std::pair<long, long>>& base,
               const std::vector<std::pair<int, double>>& caps) {
    std::vector<std::pair<long, long>> d = base;
    for (const auto& [e, cap] : caps) intersect(d, e, cap);
    for (const auto& [lo, hi] : d)
      if (lo > hi) return decidedBy_ = "caps", Check::None;
    // Most boxes are refuted by propagation alone: that on the kept propagator, which the dive
    // then starts from (where the propagation stopped short, a dive propagates afresh).
    const size_t mark = prop_.mark();
    const bool open = constrain(d);
    const bool warm = open && !prop_.stalled();
    if (!warm) prop_.undo(mark);
    if (!open) return decidedBy_ = "propagation", Check::None;
    // The box as propagated, and where the current point lies outside it: the rows near there
    // may refute it alone (local_box_search.h).
    std::vector<std::pair<long, long>> box = d;
    std::vector<int> outside;
    for (size_t k = 0; k < d.size(); ++k) {
      if (warm) box[k] = {prop_.lo(static_cast<int>(k)), prop_.hi(static_cast<int>(k))};
      if (x_[k] < box[k].first || x_[k] > box[k].second) outside.push_back(static_cast<int>(k));
    }
    std::optional<SearchProblem> boxed;
    auto inBox = [&]() -> const SearchProblem& {
      if (!boxed) {
        boxed = p_;
        for (size_t k = 0; k < d.size(); ++k)
          boxed->vars[k].lo = d[k].first, boxed->vars[k].hi = d[k].second;
      }
      return *boxed;
    };
    // On a large part a dive node costs most (assembly-120x6's 2,386 variables: 0.2-0.5 ms):
    // the point near the current one, changed only around the variables that must move, first.
    if (p_.vars.size() >= kLocalPointVariables) {
      if (std::optional<std::vector<long>> y = local_.pointNear(box, outside, x_, limits_.limits)) {
        if (warm) prop_.undo(mark);
        x_ = std::move(*y);
        return decidedBy_ = "local point", Check::Found;
      }
    }
    // Where the dive has neither found a point nor refuted the box after a short while, the rows
    // near where the point must change may refute it alone (random-general-local-300-1076: a
    // box 20,000 nodes, the relaxation and lp_solve left undecided, refuted in 3 ms), else the
    // relaxation's neighbourhood usually has a point (random parts of 793 variables: 15 ms,
    // where 20,000 dive nodes took 0.15-0.28 s); where neither, the dive goes on.
    const std::vector<long> hints = extendPoint(p_, x_);  // made only where the dive runs
    // On a small part strong branching often decides in milliseconds a box the dive takes its
    // whole budget on: the dive pauses early for it too, for as long as the dive has had, at
    // least kLpEarlyLeast (undecided, the dive goes on), on the lone entry's short budget too.
    const bool lpEarly =
        p_.vars.size() <= kLpEarlyVariables && p_.vars.size() <= limits_.lpVariables && proved_;
    const auto diveStarted = SolveClock::now();
    bool paused = false, found = false, refuted = false;
    const DivePause pause{lpEarly ? std::min(quickNodes(), earlyNodes()) : quickNodes(), [&] {
                            paused = true;
                            if (lpEarly) {
                              SearchLimits asLong = limits_.limits;
                              const auto now = SolveClock::now();
                              asLong.deadline = std::min(
                                  asLong.deadline, now + std::max<SolveClock::duration>(
                                                             now - diveStarted, kLpEarlyLeast));
                              const Check l = strongBranchingCheck(inBox(), asLong);
                              refuted = l == Check::None, found = l == Check::Found;
                              decidedBy_ = "early strong branching";
                              if (l != Check::Unknown) return true;
                            }
                            decidedBy_ = "local refutation";
                            if ((refuted = local_.refuted(box, outside, limits_.limits)))
                              return true;
                            decidedBy_ = "relaxation";
                            return found = limits_.relaxation && nearRelaxation(inBox(), d);
                          }};
    const Check c = dive(d, hints, &pause, warm);
    if (warm) prop_.undo(mark);
    if (refuted) return Check::None;
    if (found) return Check::Found;
    decidedBy_ = "dive";
    if (c != Check::Unknown) return c;
    if (!paused && !limits_.limits.stop()) {  // the dive stopped before its pause
      if ((decidedBy_ = "local refutation", local_.refuted(box, outside, limits_.limits)))
        return Check::None;
      if ((decidedBy_ = "relaxation", limits_.relaxation && nearRelaxation(inBox(), d)))
        return Check::Found;
    }
    // Strong branching proves; without proof it and the dive's full budget cost more than the
    // box is worth (random parts of 793 variables: 19 s to the same vector as 8.4 s without).
    if (p_.vars.size() > limits_.lpVariables || !proved_ || quick_) return Check::Unknown;
    decidedBy_ = "strong branching";
    return strongBranchingCheck(inBox(), shareOfTimeLeft());
  }

  /// Strong branching on lp_solve's relaxation of the box (strong_branching.h), which sees
  /// combinations of rows that propagation does not; Found makes its point the current one.
  Check strongBranchingCheck(const SearchProblem& boxed, const SearchLimits& limits) {
    const LpPoint lp = lpSolvePoint(boxed, limits, true);
    if (lp.provedInfeasible) return Check::None;
    if (lp.x && satisfies(boxed, *lp.x)) {
      x_ = *lp.x;
      return Check::Found;
    }
    return Check::Unknown;
  }

  long quickNodes() const { return limits_.quickNodes + static_cast<long>(p_.vars.size()); }
  long earlyNodes() const { return kLpEarlyNodes + 2 * static_cast<long>(p_.vars.size()); }

  /// A complete dive in domains `d` on the budget of nodes per check: Found, None when it
  /// exhausts its tree, Unknown when it stops.
  Check dive(const std::vector<std::pair<long, long>>& d, const std::vector<long>& hints,
             const DivePause* pause, bool warm) {
    std::vector<SearchVariable>& vars = reduced_.problem.vars;
    for (size_t k = 0; k < d.size(); ++k) vars[k].lo = d[k].first, vars[k].hi = d[k].second;
    SearchLimits limits = limits_.limits;
    // Without proof a dive only looks for a point, and the relaxation has had its try by then.
    limits.nodes = proved_ && !quick_ ? limits_.nodesPerCheck
                                      : std::min(limits_.nodesPerCheck, quickNodes() + 1);
    const SearchResult r = warm ? feasibilityDive(reduced_, prop_, limits, &hints, pause)
                                : feasibilityDive(reduced_, INFINITY, limits, &hints, pause);
    for (size_t k = 0; k < d.size(); ++k) vars[k].lo = p_.vars[k].lo, vars[k].hi = p_.vars[k].hi;
    nodes_ += r.nodes;
    if (r.best && satisfies(p_, *r.best)) {
      x_ = *r.best;
      return Check::Found;
    }
    return r.status == SearchStatus::Infeasible ? Check::None : Check::Unknown;
  }

  /// An integer point of `boxed` (the problem in domains `d`) near its continuous relaxation,
  /// made the current point; the relaxation is factorised when first needed, where its
  /// expected cost fits the time.
  bool nearRelaxation(const SearchProblem& boxed, const std::vector<std::pair<long, long>>& d) {
    if (!relaxationTried_) {
      relaxationTried_ = true;
      const double left =
          std::chrono::duration<double>(limits_.limits.deadline - SolveClock::now()).count();
      if (RelaxationPoint::worthFactorising(p_.vars.size(), left)) {
        relaxation_ = std::make_unique<RelaxationPoint>(p_);
        if (!relaxation_->ready()) relaxation_.reset();
      }
    }
    if (!relaxation_) return false;
    const SearchLimits limits = shareOfTimeLeft();
    const std::vector<double> relaxed = relaxation_->solve(d, limits);
    if (relaxed.empty()) return false;
    const std::optional<std::vector<long>> x = relaxationDive(boxed, relaxed, INFINITY, limits);
    if (!x || !satisfies(boxed, *x)) return false;
    x_ = *x;
    return true;
  }

  /// The search's limits with a deadline kLpShare of the time left away, at most kLpMilliseconds.
  SearchLimits shareOfTimeLeft() const {
    SearchLimits out = limits_.limits;
    const auto now = SolveClock::now();
    if (out.deadline > now)
      out.deadline = std::min(now + (out.deadline - now) / kLpShare,
                              now + std::chrono::milliseconds(kLpMilliseconds));
    return out;
  }

  /// A box no check decided, the first time: the branch and bound inside the settled domains
  /// (every point as good as the current one lies there) may still prove the optimum (true).
  /// Else the search goes on without proof from its best point, an undecided box counted as
  /// empty, each level kept where no check could lower it (random parts of 800 variables: 3.76
  /// at rank 2 before, where IIA's was 3.14); what was settled with proof is kept for `stopped`.
  bool giveUpProof() {
    SearchProblem q = p_;
    for (size_t k = 0; k < q.vars.size(); ++k)
      q.vars[k].lo = domain_[k].first, q.vars[k].hi = domain_[k].second;
    SearchLimits limits = limits_.limits;
    limits.nodes = p_.vars.size() > kFullFallbackVariables ? limits_.fallbackNodes / 10
                                                           : limits_.fallbackNodes;
    const auto started = SolveClock::now();
    const SearchResult r = lexicographicSearch(q, limits, &x_);
    if (traceChecks_)
      std::fprintf(
          stderr,
          "    level search: branch and bound in the settled levels: %s, %ld nodes, %.4f s\n",
          r.status == SearchStatus::Optimal ? "optimal" : "stopped", r.nodes,
          std::chrono::duration<double>(SolveClock::now() - started).count());
    nodes_ += r.nodes;
    if (r.best && satisfies(p_, *r.best)) x_ = *r.best;
    if (r.status == SearchStatus::Optimal) return true;
    proved_ = false;
    if (stopped_) stopped_->domains = domain_, stopped_->settledEntries = settledEntries_;
    return false;
  }

  SearchResult finish(SearchStatus status, SearchResult& out) {
    out.status = status;
    return finish(out);
  }
  SearchResult finish(SearchResult& out) {
    if (stopped_ && proved_)
      stopped_->domains = domain_, stopped_->settledEntries = settledEntries_;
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
  LocalBoxSearch local_;
  const bool traceChecks_ = solverTraceLevel() >= 2;
  std::vector<long> x_;
  const std::vector<long> start_ = x_;
  std::vector<Entry> entries_;
  std::vector<std::vector<int>> entriesOf_;  ///< per variable: its entries
  std::vector<double> least_;                ///< per entry: leastRatio, 0 when not known
  std::vector<double> withinCap_;            ///< per entry: a cap its settled domain is within
  std::vector<double> ratios_;               ///< level()'s scratch: the open entries' ratios
  std::vector<int> atLevel_;              ///< the open entries at level() (the current point's top)
  std::vector<int> changed_;              ///< narrow()'s scratch
  std::vector<char> forced_, witnessed_;  ///< per entry: run()'s flags, all 0 between levels
  std::vector<std::pair<long, long>> domain_;  ///< per variable: its bounds and settled caps
  size_t settledEntries_ = 0;   ///< entries settled at their level (forced), from the top
  bool proved_ = true;          ///< every level so far settled with proof
  const char* decidedBy_ = "";  ///< what decided the last box, for the trace
  bool quick_ = false;          ///< checks on the short budget of an unproved search
  long nodes_ = 0;
  std::unique_ptr<RelaxationPoint> relaxation_;  ///< over p_, made when first needed
  bool relaxationTried_ = false;
};

}  // namespace

SearchResult levelSearch(const SearchProblem& problem, const std::vector<long>& start,
                         const LevelSearchLimits& limits, LevelSearchState* stopped) {
  return LevelSearch(problem, start, limits, stopped).run();
}

}  // namespace iastudio
