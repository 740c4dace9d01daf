#include "solve/feasibility_dive.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include "iastudio/ratio.h"
#include "solve/domain_propagation.h"
#include "solve/equality_elimination.h"
#include "solve/goal_ratios.h"

namespace iastudio {

namespace {

/// Breadth-first over the rows from the variable in the most rows; dependent variables (their
/// values follow) after the free ones.
std::vector<int> rowGraphOrder(const SearchProblem& p, const std::vector<char>& dependent,
                               const Propagator& prop) {
  const size_t n = p.vars.size();
  std::vector<int> byDegree(n);
  for (size_t k = 0; k < n; ++k) byDegree[k] = static_cast<int>(k);
  std::stable_sort(byDegree.begin(), byDegree.end(),
                   [&](int a, int b) { return prop.rowsOf(a).size() > prop.rowsOf(b).size(); });
  std::vector<char> seen(n, 0), rowSeen(p.rows.size(), 0);
  std::vector<int> order;
  for (int start : byDegree) {
    if (seen[static_cast<size_t>(start)]) continue;
    std::deque<int> queue{start};
    seen[static_cast<size_t>(start)] = 1;
    while (!queue.empty()) {
      const int v = queue.front();
      queue.pop_front();
      order.push_back(v);
      for (const auto& [r, a] : prop.rowsOf(v)) {
        if (rowSeen[static_cast<size_t>(r)]) continue;
        rowSeen[static_cast<size_t>(r)] = 1;
        for (const auto& [w, a] : p.rows[static_cast<size_t>(r)].terms)
          if (!seen[static_cast<size_t>(w)]) seen[static_cast<size_t>(w)] = 1, queue.push_back(w);
      }
    }
  }
  std::stable_partition(order.begin(), order.end(),
                        [&](int v) { return !dependent[static_cast<size_t>(v)]; });
  return order;
}

struct Interval {
  long lo, hi;
};

// Failures before the first restart; each run then gets half as many again, plus this.
constexpr long kFirstRestart = 64;

/// The dive from `prop`'s state, its root (restricted and propagated).
SearchResult diveFrom(const Eliminated& reduced, Propagator& prop, const SearchLimits& limits,
                      const std::vector<long>* hints, const DivePause* pause);

}  // namespace

SearchResult feasibilityDive(const SearchProblem& p, const SearchLimits& limits) {
  return feasibilityDive(eliminateEqualities(p), INFINITY, limits);
}

SearchResult feasibilityDive(const Eliminated& reduced, double cap, const SearchLimits& limits,
                             const std::vector<long>* hints, const DivePause* pause) {
  SearchResult result;
  const SearchProblem& p = reduced.problem;
  Propagator prop(p);
  prop.watch(limits);
  bool open = !reduced.infeasible;
  if (std::isfinite(cap))
    for (size_t k = 0; k < p.vars.size() && open; ++k)
      if (!p.vars[k].goals.empty()) {
        const auto [lo, hi] = valuesUnderCap(p.vars[k], cap);
        open = prop.restrict(static_cast<int>(k), lo, hi);
      }
  prop.queueAll();
  if (!open || !prop.propagate()) {
    result.status = SearchStatus::Infeasible;
    return result;
  }
  if (prop.stalled() && limits.stop()) {  // the time ran out in the first propagation
    result.status = SearchStatus::Stopped;
    return result;
  }
  return diveFrom(reduced, prop, limits, hints, pause);
}

SearchResult feasibilityDive(const Eliminated& reduced, Propagator& root,
                             const SearchLimits& limits, const std::vector<long>* hints,
                             const DivePause* pause) {
  if (reduced.infeasible) {
    SearchResult result;
    result.status = SearchStatus::Infeasible;
    return result;
  }
  const size_t mark = root.mark();
  root.watch(limits);
  SearchResult result = diveFrom(reduced, root, limits, hints, pause);
  root.unwatch();
  root.undo(mark);
  return result;
}

namespace {

SearchResult diveFrom(const Eliminated& reduced, Propagator& prop, const SearchLimits& limits,
                      const std::vector<long>* hints, const DivePause* pause) {
  SearchResult result;
  const SearchProblem& p = reduced.problem;
  const size_t root = prop.mark();
  const size_t n = p.vars.size();
  // Conflict weights (dom/wdeg): a row that failed weighs more, and the variables in heavy rows
  // with narrow domains are decided first; restarts keep the weights.
  std::vector<double> weight(n, 0);
  for (size_t v = 0; v < n; ++v)
    weight[v] = static_cast<double>(prop.rowsOf(static_cast<int>(v)).size());
  const std::vector<int> order = rowGraphOrder(reduced.problem, reduced.dependent, prop);
  // Variables with goals first, free before dependent; goal-less helpers last (deciding the
  // others mostly settles them, and their domains are often unbounded). Each class in the
  // breadth-first order; a class's list drops the variables found fixed while the dive only goes
  // deeper (domains only narrow) and is made again after an undo: the choice is the same as a
  // scan of every variable, at a fraction of its cost (a scan per node was a fifth of the level
  // search's time on random parts of 800 variables).
  std::vector<int> classOrder[4];
  for (int v : order) {
    const bool dependent = reduced.dependent[static_cast<size_t>(v)] != 0;
    const bool goalless = p.vars[static_cast<size_t>(v)].goals.empty();
    classOrder[(goalless ? 2 : 0) + (dependent ? 1 : 0)].push_back(v);
  }
  std::vector<int> undecided[4];
  bool stale = true;
  auto choose = [&]() -> int {
    if (stale)
      for (int c = 0; c < 4; ++c) undecided[c] = classOrder[c];
    stale = false;
    for (std::vector<int>& list : undecided) {
      int best = -1;
      double score = -1;
      size_t kept = 0;
      for (const int v : list) {
        if (prop.fixed(v)) continue;
        list[kept++] = v;
        const double s =
            weight[static_cast<size_t>(v)] / (1.0 + static_cast<double>(prop.hi(v) - prop.lo(v)));
        if (s > score) best = v, score = s;
      }
      list.resize(kept);
      if (best >= 0) return best;
    }
    return -1;
  };
  struct Frame {
    size_t mark;
    int var;
    Interval choices[3];
    int count = 0, next = 0;
  };
  std::vector<Frame> stack;
  bool incomplete = false;  // this run cut a subtree short (creeping)
  long failures = 0, restartAt = kFirstRestart;
  bool entering = true;
  for (;;) {
    if (entering) {
      if (++result.nodes > limits.nodes || limits.stopAtStep(result.nodes, n) ||
          (pause && result.nodes == pause->after && pause->then())) {
        result.status = SearchStatus::Stopped;
        return result;
      }
      const int v = choose();
      if (v < 0) {
        std::vector<long> x(reduced.originalVariables);  // the problem's own variables
        for (size_t k = 0; k < x.size(); ++k) x[k] = prop.lo(static_cast<int>(k));
        result.best = std::move(x);
        result.status = SearchStatus::Optimal;
        return result;
      }
      const SearchVariable& var = p.vars[static_cast<size_t>(v)];
      Frame f;
      f.mark = prop.mark();
      f.var = v;
      const long lo = prop.lo(v), hi = prop.hi(v);
      const long step = prop.parity(v) >= 0 ? 2 : 1;
      long b = bestValue(var, lo, hi, prop.parity(v));
      if (hints && static_cast<size_t>(v) < hints->size()) {
        b = std::clamp((*hints)[static_cast<size_t>(v)], lo, hi);
        if (prop.parity(v) >= 0 && (b & 1L) != prop.parity(v)) b += b + 1 <= hi ? 1 : -1;
      }
      f.choices[f.count++] = {b, b};
      Interval below{lo, b - step}, above{b + step, hi};
      if (below.lo <= below.hi && above.lo <= above.hi) {
        const long bb = bestValue(var, below.lo, below.hi, prop.parity(v));
        const long ba = bestValue(var, above.lo, above.hi, prop.parity(v));
        if (compareValues(var, ba, bb) < 0) std::swap(below, above);
      }
      if (below.lo <= below.hi) f.choices[f.count++] = below;
      if (above.lo <= above.hi) f.choices[f.count++] = above;
      stack.push_back(f);
    }
    entering = false;
    while (!stack.empty() && !entering) {
      Frame& f = stack.back();
      if (prop.mark() != f.mark) stale = true;  // domains widen again
      prop.undo(f.mark);
      if (f.next == f.count) {
        stack.pop_back();
        continue;
      }
      const Interval c = f.choices[f.next++];
      entering = prop.restrict(f.var, c.lo, c.hi) && prop.propagate();
      if (!entering) {
        ++failures;
        if (const int r = prop.conflictRow(); r >= 0)
          for (const auto& [w, a] : p.rows[static_cast<size_t>(r)].terms)
            weight[static_cast<size_t>(w)] += 1;
        else
          weight[static_cast<size_t>(f.var)] += 1;
        if (failures >= restartAt) {  // start again from the root with what the weights learned
          prop.undo(root);
          stale = true;
          stack.clear();
          restartAt =
              failures + static_cast<long>(static_cast<double>(restartAt) * 0.5) + kFirstRestart;
          incomplete = false;
          entering = true;
          break;
        }
      }
      // A creeping propagation is almost surely a contradiction: leave it, but the search can
      // then no longer prove that there is no point.
      if (entering && prop.stalled()) entering = false, incomplete = true;
    }
    if (!entering) {
      // This run explored the whole tree from the root: a proof unless it cut a subtree short.
      result.status = incomplete ? SearchStatus::Stopped : SearchStatus::Infeasible;
      return result;
    }
  }
}

}  // namespace

}  // namespace iastudio
