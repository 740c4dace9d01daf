// Improving cycles of a T-join, cancelled (join_cycles.h says why the end is an optimum).

#include "solve/join_cycles.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "iastudio/ratio.h"

namespace iastudio {

namespace {

/// What flipping an edge now would remove and add, decreasing, equal pairs cancelled (a goal
/// whose ratio is the same at both values changes nothing).
void netChange(const JoinEdge& e, bool moved, std::vector<double>& removed,
               std::vector<double>& added) {
  std::vector<double> r = moved ? e.move : e.stay, a = moved ? e.stay : e.move;
  std::sort(r.begin(), r.end(), std::greater<>());
  std::sort(a.begin(), a.end(), std::greater<>());
  removed.clear(), added.clear();
  size_t i = 0, j = 0;
  while (i < r.size() || j < a.size()) {
    if (i < r.size() && j < a.size() && compareRatios(r[i], a[j]) == 0)
      ++i, ++j;
    else if (j == a.size() || (i < r.size() && r[i] > a[j]))
      removed.push_back(r[i++]);
    else
      added.push_back(a[j++]);
  }
}

class CycleSearch {
 public:
  CycleSearch(const std::vector<JoinEdge>& edges, size_t nodes, std::vector<char>& moves)
      : edges_(edges),
        moves_(moves),
        adjacent_(nodes),
        topRemoved_(edges.size()),
        topAdded_(edges.size()),
        reach_(nodes, INFINITY),
        via_(nodes, -1) {
    for (size_t k = 0; k < edges.size(); ++k) {
      adjacent_[static_cast<size_t>(edges[k].a)].push_back(static_cast<int>(k));
      adjacent_[static_cast<size_t>(edges[k].b)].push_back(static_cast<int>(k));
      refresh(k);
    }
  }

  /// One pass over the edges whose flip alone would improve, largest removed value first, each
  /// closed into a cycle when the spanning forest made at the pass's start says a closing path
  /// exists (a flip in the pass can make that stale: the next pass sees anew); true when some
  /// cycle was flipped.
  bool pass(const SearchLimits& limits, bool& stopped) {
    const std::vector<double> closing = closingLevels(topAdded_);
    std::vector<int> order;
    for (size_t k = 0; k < edges_.size(); ++k)
      if (improvesAlone(k) && below(closing[k], topRemoved_[k]))
        order.push_back(static_cast<int>(k));
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return topRemoved_[static_cast<size_t>(x)] > topRemoved_[static_cast<size_t>(y)];
    });
    bool flipped = false;
    for (int k : order) {
      if (limits.stop()) {
        stopped = true;
        return flipped;
      }
      // An earlier flip may have turned this edge over.
      if (improvesAlone(static_cast<size_t>(k)) && closeCycle(k)) flipped = true;
    }
    return flipped;
  }

  /// After the passes: whether an improving cycle can still hide behind ties. A cycle whose
  /// largest changed value V is removed by edge e* and that the passes missed holds an edge
  /// adding a value >= V that another edge's removal cancels (a tied edge, below). Letting tied
  /// edges close cycles at no cost and taking tied edges as e* too, no closing path below V for
  /// any e* proves there is none.
  [[nodiscard]] bool mayHideImprovement() const {
    const std::vector<char> tied = tiedEdges();
    if (std::find(tied.begin(), tied.end(), 1) == tied.end()) return false;
    std::vector<double> cost = topAdded_;
    for (size_t k = 0; k < cost.size(); ++k)
      if (tied[k]) cost[k] = 0;
    const std::vector<double> closing = closingLevels(cost);
    for (size_t k = 0; k < edges_.size(); ++k)
      if ((improvesAlone(k) || (tied[k] && topRemoved_[k] > 0)) &&
          below(closing[k], topRemoved_[k]))
        return true;
    return false;
  }

 private:
  /// Per edge: whether a value it adds equals (within the ratio tolerance, in a run of values
  /// each equal to the one before) a value another edge removes.
  [[nodiscard]] std::vector<char> tiedEdges() const {
    struct Value {
      double f;
      int edge;
      bool added;
    };
    std::vector<Value> values;
    std::vector<double> removed, added;
    for (size_t k = 0; k < edges_.size(); ++k) {
      netChange(edges_[k], moves_[k] != 0, removed, added);
      for (double f : removed) values.push_back({f, static_cast<int>(k), false});
      for (double f : added) values.push_back({f, static_cast<int>(k), true});
    }
    std::sort(values.begin(), values.end(),
              [](const Value& x, const Value& y) { return x.f < y.f; });
    std::vector<char> tied(edges_.size(), 0);
    for (size_t i = 0; i < values.size();) {
      size_t j = i + 1;
      while (j < values.size() && compareRatios(values[j - 1].f, values[j].f) == 0) ++j;
      // In the run [i, j): an edge adding is tied when some other edge removes.
      int remover = -1;
      bool removers = false;  // two different edges remove
      for (size_t r = i; r < j; ++r)
        if (!values[r].added) {
          if (remover >= 0 && remover != values[r].edge) removers = true;
          remover = values[r].edge;
        }
      if (remover >= 0)
        for (size_t r = i; r < j; ++r)
          if (values[r].added && (removers || values[r].edge != remover))
            tied[static_cast<size_t>(values[r].edge)] = 1;
      i = j;
    }
    return tied;
  }

  static bool below(double level, double v) { return level <= 0 || compareRatios(level, v) < 0; }

  /// Per edge k, the least largest cost over paths between k's ends that avoid k (infinite when
  /// k is a bridge), from a minimum spanning forest by cost: an edge off the forest has its
  /// forest path, no costlier than itself (its own cost stands in: the question is only whether
  /// it is below the edge's removed value, which its own is when it is asked); a forest edge has
  /// the cheapest edge off the forest whose forest path crosses it.
  [[nodiscard]] std::vector<double> closingLevels(const std::vector<double>& cost) const {
    const size_t n = adjacent_.size(), m = edges_.size();
    std::vector<int> order(m);
    for (size_t k = 0; k < m; ++k) order[k] = static_cast<int>(k);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return cost[static_cast<size_t>(x)] < cost[static_cast<size_t>(y)];
    });
    std::vector<int> set(n);
    for (size_t u = 0; u < n; ++u) set[u] = static_cast<int>(u);
    auto find = [&](int u) {
      while (set[static_cast<size_t>(u)] != u)
        u = set[static_cast<size_t>(u)] = set[static_cast<size_t>(set[static_cast<size_t>(u)])];
      return u;
    };
    std::vector<char> inForest(m, 0);
    std::vector<std::vector<int>> forest(n);
    for (int k : order) {
      const JoinEdge& e = edges_[static_cast<size_t>(k)];
      const int ra = find(e.a), rb = find(e.b);
      if (ra == rb) continue;
      set[static_cast<size_t>(ra)] = rb;
      inForest[static_cast<size_t>(k)] = 1;
      forest[static_cast<size_t>(e.a)].push_back(k);
      forest[static_cast<size_t>(e.b)].push_back(k);
    }
    // Each tree rooted: per node its parent, the edge to it, and its depth.
    std::vector<int> parentEdge(n, -1), parent(n, -1), depth(n, -1);
    for (size_t root = 0; root < n; ++root) {
      if (depth[root] >= 0) continue;
      depth[root] = 0;
      std::vector<int> stack{static_cast<int>(root)};
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        for (int k : forest[static_cast<size_t>(u)]) {
          const JoinEdge& e = edges_[static_cast<size_t>(k)];
          const int v = e.a == u ? e.b : e.a;
          if (depth[static_cast<size_t>(v)] >= 0) continue;
          depth[static_cast<size_t>(v)] = depth[static_cast<size_t>(u)] + 1;
          parent[static_cast<size_t>(v)] = u, parentEdge[static_cast<size_t>(v)] = k;
          stack.push_back(v);
        }
      }
    }
    // Off-forest edges cheapest first, each covering the forest edges of its path not covered
    // yet (a jump to the first uncovered ancestor passes over the covered ones).
    std::vector<double> level(m, INFINITY);
    for (size_t u = 0; u < n; ++u) set[u] = static_cast<int>(u);
    for (int k : order) {
      if (inForest[static_cast<size_t>(k)]) continue;
      const JoinEdge& e = edges_[static_cast<size_t>(k)];
      const double c = cost[static_cast<size_t>(k)];
      level[static_cast<size_t>(k)] = c;
      int u = find(e.a), v = find(e.b);
      while (u != v) {
        if (depth[static_cast<size_t>(u)] < depth[static_cast<size_t>(v)]) std::swap(u, v);
        level[static_cast<size_t>(parentEdge[static_cast<size_t>(u)])] = c;
        set[static_cast<size_t>(u)] = parent[static_cast<size_t>(u)];
        u = find(u);
      }
    }
    return level;
  }

  void refresh(size_t k) {
    std::vector<double>& removed = scratchRemoved_;
    std::vector<double>& added = scratchAdded_;
    netChange(edges_[k], moves_[k] != 0, removed, added);
    topRemoved_[k] = removed.empty() ? 0 : removed.front();
    topAdded_[k] = added.empty() ? 0 : added.front();
  }
  [[nodiscard]] bool improvesAlone(size_t k) const {
    return topRemoved_[k] > 0 && compareRatios(topRemoved_[k], topAdded_[k]) > 0;
  }

  /// The minimax path between edge k's ends over the other edges that add only values below
  /// the largest one k removes; flipped with k when it exists.
  bool closeCycle(int k) {
    const JoinEdge& start = edges_[static_cast<size_t>(k)];
    const double level = topRemoved_[static_cast<size_t>(k)];
    for (int u : touched_)
      reach_[static_cast<size_t>(u)] = INFINITY, via_[static_cast<size_t>(u)] = -1;
    touched_.clear();
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    reach_[static_cast<size_t>(start.a)] = 0;
    touched_.push_back(start.a);
    queue.push({0, start.a});
    bool found = false;
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (d > reach_[static_cast<size_t>(u)]) continue;
      if (u == start.b) {
        found = true;
        break;
      }
      for (int e : adjacent_[static_cast<size_t>(u)]) {
        if (e == k) continue;
        const double w = topAdded_[static_cast<size_t>(e)];
        if (w > 0 && compareRatios(w, level) >= 0) continue;
        const JoinEdge& edge = edges_[static_cast<size_t>(e)];
        const int to = edge.a == u ? edge.b : edge.a;
        const double next = std::max(d, w);
        if (next >= reach_[static_cast<size_t>(to)]) continue;
        if (std::isinf(reach_[static_cast<size_t>(to)])) touched_.push_back(to);
        reach_[static_cast<size_t>(to)] = next;
        via_[static_cast<size_t>(to)] = e;
        queue.push({next, to});
      }
    }
    if (!found) return false;
    flip(static_cast<size_t>(k));
    for (int u = start.b; u != start.a;) {
      const int e = via_[static_cast<size_t>(u)];
      flip(static_cast<size_t>(e));
      const JoinEdge& edge = edges_[static_cast<size_t>(e)];
      u = edge.a == u ? edge.b : edge.a;
    }
    return true;
  }
  void flip(size_t k) {
    moves_[k] ^= 1;
    refresh(k);
  }

  const std::vector<JoinEdge>& edges_;
  std::vector<char>& moves_;
  std::vector<std::vector<int>> adjacent_;     ///< per node: its edges
  std::vector<double> topRemoved_, topAdded_;  ///< per edge: largest value a flip removes, adds
  std::vector<double> reach_;                  ///< per node: the minimax path's largest value
  std::vector<int> via_;                       ///< per node: the path's last edge
  std::vector<int> touched_;
  std::vector<double> scratchRemoved_, scratchAdded_;
};

}  // namespace

JoinCycles cancelImprovingCycles(const std::vector<JoinEdge>& edges, size_t nodes,
                                 std::vector<char>& moves, const SearchLimits& limits) {
  CycleSearch search(edges, nodes, moves);
  bool stopped = false;
  while (search.pass(limits, stopped) && !stopped) {
  }
  if (stopped) return JoinCycles::Stopped;
  return search.mayHideImprovement() ? JoinCycles::Settled : JoinCycles::Optimal;
}

}  // namespace iastudio
