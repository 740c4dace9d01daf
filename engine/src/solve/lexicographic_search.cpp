#include "solve/lexicographic_search.h"

#include <algorithm>
#include <functional>
#include <utility>

#include "iastudio/ratio.h"
#include "solve/domain_propagation.h"
#include "solve/equality_elimination.h"
#include "solve/goal_ratios.h"

namespace iastudio {

std::vector<double> problemRatios(const SearchProblem& p, const std::vector<long>& x) {
  std::vector<double> f;
  for (size_t k = 0; k < p.vars.size(); ++k) appendRatios(p.vars[k], x[k], f);
  std::sort(f.begin(), f.end(), std::greater<>());
  return f;
}

namespace {

struct Interval {
  long lo, hi;
};

struct Domain {
  long lo = 1, hi = 0;  ///< empty: no domain evaluated yet
  int parity = -1;
  bool operator==(const Domain& o) const { return lo == o.lo && hi == o.hi && parity == o.parity; }
};

class LexicographicSearch {
 public:
  LexicographicSearch(Eliminated reduced, const SearchLimits& limits,
                      const std::vector<long>* incumbent)
      : limits_(limits),
        reduced_(std::move(reduced)),
        vars_(reduced_.problem.vars),
        n_(reduced_.originalVariables),
        prop_(reduced_.problem),
        bestAt_(reduced_.problem.vars.size(), 0),
        worstAt_(reduced_.problem.vars.size(), 0),
        evaluatedOn_(reduced_.problem.vars.size()) {
    if (incumbent) setIncumbent(*incumbent, false);
  }

  SearchResult run() {
    prop_.queueAll();
    bool exhausted = true;
    if (!reduced_.infeasible && prop_.propagate()) exhausted = descend();
    SearchResult r;
    r.nodes = nodes_;
    r.best = best_;
    r.improved = improved_;
    if (!exhausted || incomplete_)
      r.status = SearchStatus::Stopped;
    else
      r.status = best_ ? SearchStatus::Optimal : SearchStatus::Infeasible;
    return r;
  }

 private:
  struct Frame {
    size_t mark;
    int var;
    Interval choices[3];
    int count = 0, next = 0;
  };

  void setIncumbent(const std::vector<long>& x, bool found) {
    best_ = x;
    bestRatios_.clear();
    for (size_t k = 0; k < n_; ++k) appendRatios(vars_[k], x[k], bestRatios_);
    std::sort(bestRatios_.begin(), bestRatios_.end(), std::greater<>());
    cap_ = bestRatios_.empty() ? 0 : bestRatios_.front();
    improved_ = improved_ || found;
    capOf_.resize(n_);
    for (size_t k = 0; k < n_; ++k)
      if (!vars_[k].goals.empty()) capOf_[k] = valuesUnderCap(vars_[k], cap_);
  }

  /// The node's bound against the incumbent, after capping every domain; false: prune. Leaves
  /// each variable's best value in its domain in best_ (for choose()).
  bool promising() {
    if (best_ && !bestRatios_.empty()) {
      for (size_t k = 0; k < n_; ++k) {
        if (vars_[k].goals.empty()) continue;
        const auto [lo, hi] = capOf_[k];
        const int v = static_cast<int>(k);
        if ((lo > prop_.lo(v) || hi < prop_.hi(v)) && !prop_.restrict(v, lo, hi)) return false;
      }
      if (!prop_.propagate()) return false;
      if (prop_.stalled()) {
        incomplete_ = true;
        return false;
      }
    }
    double worst = 1;
    const auto& vars = reduced_.problem.vars;
    for (size_t k = 0; k < vars.size(); ++k) {
      const int v = static_cast<int>(k);
      // Most domains are as they were at the last node: their best value is known.
      const Domain now{prop_.lo(v), prop_.hi(v), prop_.parity(v)};
      if (!(now == evaluatedOn_[k])) {
        evaluatedOn_[k] = now;
        bestAt_[k] = now.lo == now.hi ? now.lo : bestValue(vars[k], now.lo, now.hi, now.parity);
        worstAt_[k] = vars[k].goals.empty() ? 0 : maxRatio(vars[k], bestAt_[k]);
      }
      worst = std::max(worst, worstAt_[k]);
    }
    if (!best_) return true;
    // The largest entries decide most nodes: a bound whose worst ratio is below the incumbent's
    // is better, one above it is worse; only a tie needs the whole vectors.
    const double top = bestRatios_.empty() ? 1 : bestRatios_.front();
    if (const int c = compareRatios(worst, top); c != 0) return c < 0;
    bound_.clear();
    for (size_t k = 0; k < n_; ++k) appendRatios(vars_[k], bestAt_[k], bound_);
    return lexicographicallySmaller(bound_, bestRatios_);
  }

  /// Whether the multiset `values` sorted decreasing is smaller than `sorted`; a heap pops the
  /// largest values one at a time, so a difference near the top costs no full sort.
  static bool lexicographicallySmaller(std::vector<double>& values,
                                       const std::vector<double>& sorted) {
    std::make_heap(values.begin(), values.end());
    auto end = values.end();
    for (size_t i = 0; i < sorted.size(); ++i) {
      if (end == values.begin()) return true;  // a prefix: smaller
      std::pop_heap(values.begin(), end);
      --end;
      const int c = compareRatios(*end, sorted[i]);
      if (c != 0) return c < 0;
    }
    return false;  // equal, or longer
  }

  /// The variable to branch on, or -1 when every variable is fixed. Variables with goals first,
  /// free before dependent (those follow from the free ones through their defining rows); then
  /// goal-less helpers, which deciding the others mostly settles.
  int choose() const {
    for (const bool goals : {true, false})
      for (const bool dependents : {false, true})
        if (const int v = choose(goals, dependents); v >= 0) return v;
    return -1;
  }
  int choose(bool goals, bool dependents) const {
    int chosen = -1;
    double worst = -1;
    long width = 0;
    for (size_t k = 0; k < reduced_.problem.vars.size(); ++k) {
      const int v = static_cast<int>(k);
      if (prop_.fixed(v) || (reduced_.dependent[k] != 0) != dependents ||
          reduced_.problem.vars[k].goals.empty() == goals)
        continue;
      const double f = worstAt_[k];
      const long w = prop_.hi(v) - prop_.lo(v);
      if (f > worst || (f == worst && w < width)) chosen = v, worst = f, width = w;
    }
    return chosen;
  }

  Frame branch(int v) const {
    Frame f;
    f.mark = prop_.mark();
    f.var = v;
    const long lo = prop_.lo(v), hi = prop_.hi(v);
    const int parity = prop_.parity(v);
    const long step = parity >= 0 ? 2 : 1;
    const SearchVariable& var = reduced_.problem.vars[static_cast<size_t>(v)];
    const long b = bestValue(var, lo, hi, parity);
    f.choices[f.count++] = {b, b};
    Interval below{lo, b - step}, above{b + step, hi};
    const bool hasBelow = below.lo <= below.hi, hasAbove = above.lo <= above.hi;
    if (hasBelow && hasAbove) {
      const long bb = bestValue(var, below.lo, below.hi, parity);
      const long ba = bestValue(var, above.lo, above.hi, parity);
      if (compareValues(var, ba, bb) < 0) std::swap(below, above);
      f.choices[f.count++] = below;
      f.choices[f.count++] = above;
    } else if (hasBelow) {
      f.choices[f.count++] = below;
    } else if (hasAbove) {
      f.choices[f.count++] = above;
    }
    return f;
  }

  /// Depth first from the propagated root; false when stopped by the limits.
  bool descend() {
    std::vector<Frame> stack;
    bool entering = true;  // at a node whose propagation succeeded
    for (;;) {
      if (entering) {
        ++nodes_;
        if (nodes_ > limits_.nodes || ((nodes_ & 63) == 0 && limits_.stop())) return false;
        if (promising()) {
          const int v = choose();
          if (v < 0) {
            std::vector<long> x(n_);  // the problem's own variables
            for (size_t k = 0; k < x.size(); ++k) x[k] = prop_.lo(static_cast<int>(k));
            setIncumbent(x, true);
          } else {
            stack.push_back(branch(v));
          }
        }
      }
      // Take the next choice of the deepest frame that has one.
      entering = false;
      while (!stack.empty() && !entering) {
        Frame& f = stack.back();
        prop_.undo(f.mark);
        if (f.next == f.count) {
          stack.pop_back();
          continue;
        }
        const Interval c = f.choices[f.next++];
        entering = prop_.restrict(f.var, c.lo, c.hi) && prop_.propagate();
        if (entering && prop_.stalled()) entering = false, incomplete_ = true;  // as in the dive
      }
      if (stack.empty() && !entering) return true;
    }
  }

  const SearchLimits& limits_;
  const Eliminated reduced_;
  const std::vector<SearchVariable>& vars_;  ///< the problem's own variables first
  const size_t n_;                           ///< how many of them are its own
  Propagator prop_;
  std::optional<std::vector<long>> best_;
  std::vector<double> bestRatios_, bound_;
  std::vector<std::pair<long, long>> capOf_;  ///< per variable: its values under the cap
  std::vector<long> bestAt_;                  ///< per variable: its best value in the node
  std::vector<double> worstAt_;               ///< and its largest ratio there
  std::vector<Domain> evaluatedOn_;           ///< and the domain they were found in
  double cap_ = 0;
  bool improved_ = false;
  bool incomplete_ = false;  ///< a subtree was left unexplored (creeping propagation)
  long nodes_ = 0;
};

}  // namespace

SearchResult lexicographicSearch(const SearchProblem& problem, const SearchLimits& limits,
                                 const std::vector<long>* incumbent) {
  return LexicographicSearch(eliminateEqualities(problem), limits, incumbent).run();
}

SearchResult lexicographicSearch(Eliminated reduced, const SearchLimits& limits,
                                 const std::vector<long>* incumbent) {
  return LexicographicSearch(std::move(reduced), limits, incumbent).run();
}

}  // namespace iastudio
