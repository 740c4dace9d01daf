// The exact T-join solve of parity-only components (parity_join.h says why it is exact).

#include "solve/parity_join.h"

// LEMON's blossom data is copied before all its fields are set; GCC reports that where the
// template is instantiated, here, although the header is a system one.
#pragma GCC diagnostic push
#if !defined(__clang__)  // clang has no such warning (the fuzzing build uses clang)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <lemon/list_graph.h>
#include <lemon/matching.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <functional>
#include <optional>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "iastudio/ratio.h"
#include "solve/goal_ratios.h"
#include "solve/join_cycles.h"

// LEMON declares dualScale in its classes only; `dualScale * weight` with a multiprecision weight
// binds it to a reference (an odr-use), which needs these definitions unless the optimiser folds
// the constant (it does at -O3, not in the sanitizer build; clang refers to both matchings').
namespace lemon {
template <typename GR, typename WM>
const int MaxWeightedMatching<GR, WM>::dualScale;
template <typename GR, typename WM>
const int MaxWeightedPerfectMatching<GR, WM>::dualScale;
template <typename GR, typename WM>
const int MaxWeightedFractionalMatching<GR, WM>::dualScale;
template <typename GR, typename WM>
const int MaxWeightedPerfectFractionalMatching<GR, WM>::dualScale;
}  // namespace lemon

namespace iastudio {

namespace {

namespace mp = boost::multiprecision;

// The shortest-path trees kept for an exact matching: |T| x nodes entries (hashed, ~40 bytes).
constexpr size_t kMaxTreeEntries = 4'000'000;
// Branch-and-bound nodes on the rows' ranges before the caller's general method takes over.
constexpr int kMaxNodes = 5000;
// With approximate weights, the terminals each terminal may pair with at first.
constexpr size_t kNearestTerminals = 24;

/// A variable's best value and its best value of the other parity, with their ratios.
struct Choice {
  long best = 0, other = 0;
  bool canMove = false;
  std::vector<double> fBest, fOther;  ///< every goal's ratio at each
};

struct Arc {
  int to, variable;
};
using Graph = std::vector<std::vector<Arc>>;  ///< rows, then one free node

template <class Weight>
Weight toWeight(const mp::cpp_int& v) {
  if constexpr (std::is_same_v<Weight, long long>)
    return v.convert_to<long long>();
  else
    return Weight(v);
}
template <class Weight>
Weight toWeight(double v) {
  return v;
}

/// Shortest paths from terminals over the rows' graph (costs >= 0), each tree kept.
template <class Weight>
class TerminalTrees {
 public:
  TerminalTrees(const Graph& graph, const std::vector<Weight>& cost,
                const std::vector<int>& terminals)
      : graph_(graph),
        cost_(cost),
        terminals_(terminals),
        terminalIndex_(graph.size(), -1),
        dist_(graph.size()),
        done_(graph.size(), 0),
        tree_(terminals.size()) {
    for (size_t i = 0; i < terminals.size(); ++i)
      terminalIndex_[static_cast<size_t>(terminals[i])] = static_cast<int>(i);
  }

  /// Dijkstra from terminal i, calling reached(j, distance) on every terminal it settles (i
  /// too) until that returns false.
  template <class Reached>
  void grow(size_t i, Reached reached) {
    search(i, reached);
    // Each node's last parent, sorted by node for flipPath: one array a tree (a hash map a tree
    // took a fifth of a second to free on 3,362 terminals).
    std::stable_sort(parents_.begin(), parents_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::pair<int, Parent>>& tree = tree_[i];
    tree.clear();
    for (size_t k = 0; k < parents_.size(); ++k)
      if (k + 1 == parents_.size() || parents_[k + 1].first != parents_[k].first)
        tree.push_back(parents_[k]);
  }

  /// Flips, in `moves`, the variables on tree i's path to terminal j (paths that overlap cancel).
  void flipPath(size_t i, size_t j, std::vector<char>& moves) const {
    const int root = terminals_[i];
    const std::vector<std::pair<int, Parent>>& tree = tree_[i];
    for (int u = terminals_[j]; u != root;) {
      const auto at = std::lower_bound(tree.begin(), tree.end(), u,
                                       [](const auto& e, int node) { return e.first < node; });
      if (at == tree.end() || at->first != u) throw std::logic_error("parity join: no tree path");
      moves[static_cast<size_t>(at->second.variable)] ^= 1;
      u = at->second.node;
    }
  }

 private:
  struct Parent {
    int node, variable;
  };

  template <class Reached>
  void search(size_t i, Reached reached) {
    for (int u : touched_) dist_[static_cast<size_t>(u)].reset(), done_[static_cast<size_t>(u)] = 0;
    touched_.clear();
    parents_.clear();
    using Item = std::pair<Weight, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    const int start = terminals_[i];
    dist_[static_cast<size_t>(start)] = Weight(0);
    touched_.push_back(start);
    queue.push({Weight(0), start});
    while (!queue.empty()) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (done_[static_cast<size_t>(u)]) continue;
      done_[static_cast<size_t>(u)] = 1;
      if (const int j = terminalIndex_[static_cast<size_t>(u)];
          j >= 0 && !reached(static_cast<size_t>(j), d))
        return;
      for (const Arc& a : graph_[static_cast<size_t>(u)]) {
        const Weight next = d + cost_[static_cast<size_t>(a.variable)];
        std::optional<Weight>& known = dist_[static_cast<size_t>(a.to)];
        if (known && *known <= next) continue;
        if (!known) touched_.push_back(a.to);
        known = next;
        parents_.push_back({a.to, {u, a.variable}});
        queue.push({next, a.to});
      }
    }
  }

  const Graph& graph_;
  const std::vector<Weight>& cost_;
  const std::vector<int>& terminals_;
  std::vector<int> terminalIndex_;
  std::vector<std::optional<Weight>> dist_;
  std::vector<char> done_;
  std::vector<int> touched_;
  std::vector<std::pair<int, Parent>> parents_;            ///< the search's, in order set
  std::vector<std::vector<std::pair<int, Parent>>> tree_;  ///< per terminal, sorted by node
};

/// The variables to move: a minimum-cost T-join, or nullopt when none exists (the terminals of
/// some connected part are odd in number). With `nearest` > 0 a terminal pairs only with its
/// `nearest` closest terminals (a maximum matching of those pairs, cheapest among maximum ones)
/// and any left over with the closest other one left over: far cheaper on thousands of
/// terminals, not exact (it serves approximate weights, whose point is not claimed optimal).
/// At the time limit it stops, `stopped` set, with nullopt (then no proof): the terminals' trees
/// take most of its time (paved perturbed pave1_EE: 1.3 s for 6,724 rows).
template <class Weight, class Cost>
std::optional<std::vector<char>> minimumJoin(const Graph& graph, const std::vector<Cost>& exactCost,
                                             const std::vector<int>& terminals,
                                             const SearchLimits& limits, bool& stopped,
                                             size_t nearest = 0) {
  std::vector<Weight> cost(exactCost.size());
  for (size_t k = 0; k < cost.size(); ++k) cost[k] = toWeight<Weight>(exactCost[k]);
  const size_t t = terminals.size();
  const size_t wanted = nearest == 0 ? t : std::min(t, nearest + 1);  // itself included
  TerminalTrees<Weight> trees(graph, cost, terminals);
  struct Pair {
    size_t i, j;  ///< i < j; the path is in tree `from` (i or j)
    size_t from;
    Weight length;
  };
  std::vector<Pair> candidates;
  std::unordered_map<size_t, size_t> pairIndex;  // i * t + j -> candidates
  Weight longest = Weight(0);
  auto late = [&] { return stopped = limits.stop(); };
  for (size_t i = 0; i < t; ++i) {
    if ((i & 15) == 15 && late()) return std::nullopt;
    size_t settled = 0;
    trees.grow(i, [&](size_t j, const Weight& d) {
      const size_t a = std::min(i, j), b = std::max(i, j);
      if (a != b && pairIndex.emplace(a * t + b, candidates.size()).second) {
        candidates.push_back({a, b, i, d});
        longest = std::max(longest, d);
      }
      return ++settled < wanted;
    });
  }
  if (late()) return std::nullopt;
  lemon::ListGraph pairs;
  std::vector<lemon::ListGraph::Node> node(t);
  for (size_t i = 0; i < t; ++i) node[i] = pairs.addNode();
  lemon::ListGraph::EdgeMap<Weight> weight(pairs);
  std::vector<int> mate(t, -1);
  if (nearest == 0) {
    // The cheapest pairing of the terminals (maximum weight of the negated distances).
    for (const Pair& c : candidates) weight[pairs.addEdge(node[c.i], node[c.j])] = -c.length;
    lemon::MaxWeightedPerfectMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<Weight>> matching(
        pairs, weight);
    if (!matching.run()) return std::nullopt;  // some terminal cannot be paired: parity fails
    for (size_t i = 0; i < t; ++i) mate[i] = pairs.id(matching.mate(node[i]));
  } else {
    // A bonus above every possible sum of lengths makes the most pairs worth the most.
    const Weight bonus = (longest + Weight(1)) * Weight(static_cast<double>(t + 1));
    for (const Pair& c : candidates) weight[pairs.addEdge(node[c.i], node[c.j])] = bonus - c.length;
    lemon::MaxWeightedMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<Weight>> matching(
        pairs, weight);
    matching.run();
    for (size_t i = 0; i < t; ++i)
      if (matching.mate(node[i]) != lemon::INVALID) mate[i] = pairs.id(matching.mate(node[i]));
  }
  std::vector<char> moves(cost.size(), 0);
  for (size_t i = 0; i < t; ++i) {
    if ((i & 63) == 63 && late()) return std::nullopt;  // the flips: a third of the trees' time
    const int j = mate[i];
    if (j < static_cast<int>(i)) continue;
    const Pair& c = candidates[pairIndex.at(i * t + static_cast<size_t>(j))];
    trees.flipPath(c.from, c.from == i ? static_cast<size_t>(j) : i, moves);
  }
  // Terminals the near pairs left single: each with the closest other single one.
  for (size_t i = 0; i < t; ++i) {
    if (mate[i] >= 0) continue;
    if (late()) return std::nullopt;
    int partner = -1;
    trees.grow(i, [&](size_t j, const Weight&) {
      if (j == i || mate[j] >= 0) return true;
      partner = static_cast<int>(j);
      return false;
    });
    if (partner < 0) return std::nullopt;
    mate[i] = partner, mate[static_cast<size_t>(partner)] = static_cast<int>(i);
    trees.flipPath(i, static_cast<size_t>(partner), moves);
  }
  return moves;
}

__int128 rowSum(const SearchRow& row, const std::vector<long>& x) {
  __int128 s = 0;
  for (const auto& [k, a] : row.terms) s += static_cast<__int128>(a) * x[static_cast<size_t>(k)];
  return s;
}

/// The parity relaxation at some bounds: its optimum, or a proof that no point has the rows'
/// parities, or too large to solve here.
struct Relaxation {
  enum class Kind { Point, NoParity, TooLarge, Stopped } kind = Kind::TooLarge;
  std::vector<long> x;
  bool approximate = false;  ///< weights too large to be exact: a good point, not an optimum
};

/// The component with, per variable, the rows where its coefficient is odd.
class ParityComponent {
 public:
  explicit ParityComponent(const SearchProblem& p) : p_(p), oddRows_(p.vars.size()) {
    for (size_t r = 0; r < p.rows.size(); ++r)
      for (const auto& [k, a] : p.rows[r].terms)
        if (a % 2 != 0) oddRows_[static_cast<size_t>(k)].push_back(static_cast<int>(r));
  }

  [[nodiscard]] const SearchProblem& problem() const { return p_; }

  /// The lexicographic optimum of the parity rows alone within [lo, hi] (ranges left out).
  [[nodiscard]] Relaxation relax(const std::vector<long>& low, const std::vector<long>& high,
                                 const SearchLimits& limits) const {
    if (limits.stop()) return {Relaxation::Kind::Stopped, {}, false};
    const size_t n = p_.vars.size();
    std::vector<Choice> choice(n);
    for (size_t k = 0; k < n; ++k) {
      const SearchVariable& v = p_.vars[k];
      const auto [lo, hi] = withParity(low[k], high[k], v.parity);
      if (lo > hi) return {Relaxation::Kind::NoParity, {}};
      Choice& c = choice[k];
      c.best = bestValue(v, lo, hi, v.parity);
      appendRatios(v, c.best, c.fBest);
      if (v.parity < 0) {
        const int otherParity = static_cast<int>((c.best & 1L) ^ 1L);
        const auto [olo, ohi] = withParity(lo, hi, otherParity);
        if (olo <= ohi) {
          c.canMove = true;
          c.other = bestValue(v, olo, ohi, otherParity);
          appendRatios(v, c.other, c.fOther);
        }
      }
    }
    // Weights per distinct ratio, smallest first: W[l] exceeds every sum of lower levels'
    // possible count changes, so sum W(level(f_j)) orders points as their ratio vectors do.
    std::vector<double> levels;
    for (const Choice& c : choice)
      if (c.canMove) {
        levels.insert(levels.end(), c.fBest.begin(), c.fBest.end());
        levels.insert(levels.end(), c.fOther.begin(), c.fOther.end());
      }
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    auto level = [&](double f) {
      return static_cast<size_t>(std::lower_bound(levels.begin(), levels.end(), f) -
                                 levels.begin());
    };
    std::vector<long> changes(levels.size(), 0);
    for (const Choice& c : choice)
      if (c.canMove) {
        for (double f : c.fBest) ++changes[level(f)];
        for (double f : c.fOther) ++changes[level(f)];
      }
    // total + 1 is the product of (changes + 1) over the levels: where it is far beyond the
    // 511 bits of exact weights, they are not worked out (a fifth of a second of big-integer
    // sums on the perturbed pave1_EE, whose join then weighs ratios approximately anyway).
    double totalBits = 0;
    for (long c : changes) totalBits += std::log2(static_cast<double>(c) + 1);
    const bool exactTooLarge = totalBits > 600;
    std::vector<mp::cpp_int> weightOf(exactTooLarge ? 0 : levels.size());
    mp::cpp_int total = 0;
    for (size_t l = 0; l < weightOf.size(); ++l) {
      weightOf[l] = total + 1;
      total += changes[l] * weightOf[l];
    }
    // Moving variables are edges between their odd rows, or to the free node.
    std::vector<mp::cpp_int> cost(n, 0);
    const size_t freeNode = p_.rows.size();
    Graph graph(p_.rows.size() + 1);
    for (size_t k = 0; k < n; ++k) {
      const Choice& c = choice[k];
      if (!c.canMove || oddRows_[k].empty()) continue;
      if (!exactTooLarge) {
        for (double f : c.fOther) cost[k] += weightOf[level(f)];
        for (double f : c.fBest) cost[k] -= weightOf[level(f)];
      }
      const auto a = static_cast<size_t>(oddRows_[k][0]);
      const size_t b = oddRows_[k].size() == 2 ? static_cast<size_t>(oddRows_[k][1]) : freeNode;
      graph[a].push_back({static_cast<int>(b), static_cast<int>(k)});
      graph[b].push_back({static_cast<int>(a), static_cast<int>(k)});
    }
    if (limits.stop()) return {Relaxation::Kind::Stopped, {}, false};
    std::vector<long> x(n, 0);
    for (size_t k = 0; k < n; ++k) x[k] = choice[k].best;
    std::vector<int> terminals;
    for (size_t r = 0; r < p_.rows.size(); ++r)
      if (static_cast<int>(rowSum(p_.rows[r], x) & 1) != p_.rows[r].residue)
        terminals.push_back(static_cast<int>(r));
    if (terminals.size() % 2 == 1) terminals.push_back(static_cast<int>(freeNode));
    if (!terminals.empty()) {
      // Every terminal's whole shortest-path tree, as the exact pairing needs: too much memory?
      const bool completeTooLarge = terminals.size() * graph.size() > kMaxTreeEntries;
      // Room for a matching's total (|T|/2 paths, none above `total`), LEMON's dual scale 4, sign.
      const size_t bits =
          exactTooLarge ? 601 : mp::msb(total + 1) + 1 + mp::msb(mp::cpp_int(terminals.size())) + 8;
      std::optional<std::vector<char>> moves;
      bool approximate = false, stopped = false;
      if (bits > 511) {
        // Too many distinct ratios for exact weights: weigh each ratio f by f^a instead, with a
        // such that the largest is about a million (a p-norm, near the lexicographic order at
        // the top of the vector). The point is good; it is not proved optimal.
        approximate = true;
        double largest = 1;
        for (const Choice& c : choice)
          for (double f : c.fOther) largest = std::max(largest, f);
        const double a = std::max(2.0, std::log(1e6) / std::log(std::max(largest, 1.0001)));
        std::vector<double> approx(n, 0);
        for (size_t k = 0; k < n; ++k) {
          const Choice& c = choice[k];
          if (!c.canMove) continue;
          for (double f : c.fOther) approx[k] += std::pow(f, a);
          for (double f : c.fBest) approx[k] -= std::pow(f, a);
          approx[k] = std::max(0.0, approx[k]);
        }
        // Near neighbours only: an exact pairing of thousands of terminals takes minutes.
        moves = minimumJoin<double>(graph, approx, terminals, limits, stopped,
                                    terminals.size() > kNearestTerminals ? kNearestTerminals : 0);
        // Then the join's improving cycles, cancelled in the exact order: with no tie left to
        // hide one, the join is the optimum after all (join_cycles.h).
        if (moves) approximate = !cancelCycles(choice, graph.size(), *moves, limits);
      } else if (completeTooLarge) {
        return {};
      } else if (bits <= 63)
        moves = minimumJoin<long long>(graph, cost, terminals, limits, stopped);
      else if (bits <= 127)
        moves = minimumJoin<mp::int128_t>(graph, cost, terminals, limits, stopped);
      else if (bits <= 255)
        moves = minimumJoin<mp::int256_t>(graph, cost, terminals, limits, stopped);
      else
        moves = minimumJoin<mp::int512_t>(graph, cost, terminals, limits, stopped);
      if (stopped) return {Relaxation::Kind::Stopped, {}, false};
      if (!moves) return {Relaxation::Kind::NoParity, {}, false};  // structure alone: a proof
      for (size_t k = 0; k < n; ++k)
        if ((*moves)[k]) x[k] = choice[k].other;
      return {Relaxation::Kind::Point, std::move(x), approximate};
    }
    return {Relaxation::Kind::Point, std::move(x), false};
  }

  /// Improving cycles of the join `moves` cancelled: true when it is then proved optimal.
  bool cancelCycles(const std::vector<Choice>& choice, size_t nodes, std::vector<char>& moves,
                    const SearchLimits& limits) const {
    std::vector<JoinEdge> edges;
    std::vector<size_t> variableOf;
    std::vector<char> edgeMoves;
    const int freeNode = static_cast<int>(p_.rows.size());
    for (size_t k = 0; k < choice.size(); ++k) {
      const Choice& c = choice[k];
      if (!c.canMove || oddRows_[k].empty()) continue;
      JoinEdge e;
      e.a = oddRows_[k][0];
      e.b = oddRows_[k].size() == 2 ? oddRows_[k][1] : freeNode;
      e.stay = c.fBest, e.move = c.fOther;
      edges.push_back(std::move(e));
      variableOf.push_back(k);
      edgeMoves.push_back(moves[k]);
    }
    const JoinCycles result = cancelImprovingCycles(edges, nodes, edgeMoves, limits);
    for (size_t i = 0; i < edges.size(); ++i) moves[variableOf[i]] = edgeMoves[i];
    return result == JoinCycles::Optimal;
  }

  /// A row whose sum leaves its range at x, or -1.
  [[nodiscard]] int violatedRow(const std::vector<long>& x) const {
    for (size_t r = 0; r < p_.rows.size(); ++r) {
      const __int128 s = rowSum(p_.rows[r], x);
      if (s < p_.rows[r].lo || s > p_.rows[r].hi) return static_cast<int>(r);
    }
    return -1;
  }

 private:
  const SearchProblem& p_;
  std::vector<std::vector<int>> oddRows_;
};

/// A branch-and-bound node: bound changes from the component's own bounds, and its relaxation.
struct Node {
  std::vector<std::tuple<int, long, long>> bounds;  ///< (variable, lo, hi), later ones win
  std::vector<long> x;
  std::vector<double> f;
};
struct WorseNode {
  bool operator()(const Node& a, const Node& b) const { return a.f > b.f; }
};

ParityJoinResult finished(ParityJoinStatus status, std::vector<long> x = {}) {
  ParityJoinResult r;
  r.status = status, r.x = std::move(x);
  return r;
}

std::vector<double> ratiosOf(const SearchProblem& p, const std::vector<long>& x) {
  std::vector<double> f;
  for (size_t k = 0; k < p.vars.size(); ++k) appendRatios(p.vars[k], x[k], f);
  return sortedDecreasing(std::move(f));
}

/// The component's optimum: its parity relaxation, then branch and bound on the rows' ranges.
/// Best first on the relaxations' ratio vectors (lower bounds of their subtrees), so the first
/// node whose relaxation keeps every range is optimal; a range-feasible child is an incumbent that
/// prunes every node not better than it. Infeasible when the root has no point with the rows'
/// parities or the tree runs out without a point: both are proofs.
ParityJoinResult search(const ParityComponent& c, const SearchLimits& limits) {
  const SearchProblem& p = c.problem();
  std::vector<long> rootLo, rootHi;
  for (const SearchVariable& v : p.vars) rootLo.push_back(v.lo), rootHi.push_back(v.hi);
  std::priority_queue<Node, std::vector<Node>, WorseNode> open;
  std::optional<Node> incumbent;
  // stopped: a relaxation cut short by the time limit, its subtree unsearched (no proof after).
  bool tooLarge = false, approximate = false, stopped = false;
  auto consider = [&](Node node, std::optional<Relaxation> known = std::nullopt) {
    std::vector<long> lo = rootLo, hi = rootHi;
    for (const auto& [k, l, h] : node.bounds)
      lo[static_cast<size_t>(k)] = l, hi[static_cast<size_t>(k)] = h;
    Relaxation relaxed = known ? std::move(*known) : c.relax(lo, hi, limits);
    if (relaxed.kind == Relaxation::Kind::TooLarge) tooLarge = true;
    if (relaxed.kind == Relaxation::Kind::Stopped) stopped = true;
    approximate = approximate || relaxed.approximate;
    if (relaxed.kind != Relaxation::Kind::Point) return;
    node.x = std::move(relaxed.x);
    node.f = ratiosOf(p, node.x);
    if (incumbent && node.f >= incumbent->f) return;
    if (c.violatedRow(node.x) < 0)
      incumbent = std::move(node);
    else
      open.push(std::move(node));
  };
  Relaxation root = c.relax(rootLo, rootHi, limits);
  if (root.kind == Relaxation::Kind::NoParity) return finished(ParityJoinStatus::Infeasible);
  consider({}, std::move(root));
  for (int explored = 0; !open.empty() && !tooLarge; ++explored) {
    if (incumbent && open.top().f >= incumbent->f) break;
    // Approximate weights order the tree only roughly, so the first point is as good a start as
    // a long search would give: the general method's neighbourhoods improve it further.
    if (incumbent && approximate) return finished(ParityJoinStatus::Stopped, incumbent->x);
    if (explored >= kMaxNodes || limits.stop())
      return incumbent ? finished(ParityJoinStatus::Stopped, incumbent->x)
                       : finished(ParityJoinStatus::NoPoint);
    Node node = open.top();
    open.pop();
    // Row r's sum is out of range: some variable must move it back. Child i moves the i-th
    // candidate by at least one and forbids the earlier candidates to: the children partition
    // the node (none moving leaves the row out of range).
    const SearchRow& row = p.rows[static_cast<size_t>(c.violatedRow(node.x))];
    const bool raise = rowSum(row, node.x) < row.lo;
    std::vector<std::tuple<int, long, long>> held;
    auto bound = [&](int k, bool low) {
      long l = rootLo[static_cast<size_t>(k)], h = rootHi[static_cast<size_t>(k)];
      for (const auto& [j, bl, bh] : node.bounds)
        if (j == k) l = bl, h = bh;
      return low ? l : h;
    };
    for (const auto& [k, a] : row.terms) {
      const long v = node.x[static_cast<size_t>(k)];
      const bool up = (a > 0) == raise;  // the direction that helps
      const long l = bound(k, true), h = bound(k, false);
      if (up ? v >= h : v <= l) continue;
      Node child;
      child.bounds = node.bounds;
      child.bounds.insert(child.bounds.end(), held.begin(), held.end());
      child.bounds.emplace_back(k, up ? v + 1 : l, up ? h : v - 1);
      consider(std::move(child));
      held.emplace_back(k, up ? l : v, up ? v : h);
    }
  }
  if (tooLarge) return finished(ParityJoinStatus::NotApplicable);
  if (stopped)
    return incumbent ? finished(ParityJoinStatus::Stopped, incumbent->x)
                     : finished(ParityJoinStatus::NoPoint);
  if (!incumbent)
    return finished(approximate ? ParityJoinStatus::NoPoint : ParityJoinStatus::Infeasible);
  return finished(approximate ? ParityJoinStatus::Stopped : ParityJoinStatus::Optimal,
                  incumbent->x);
}

}  // namespace

bool parityJoinApplies(const SearchProblem& p) {
  if (p.rows.empty()) return false;
  std::vector<int> odd(p.vars.size(), 0);
  for (const SearchRow& r : p.rows) {
    if (!r.even) return false;
    for (const auto& [k, a] : r.terms)
      if (a % 2 != 0 && ++odd[static_cast<size_t>(k)] > 2) return false;
  }
  return true;
}

ParityJoinResult solveParityJoin(const SearchProblem& p, const SearchLimits& limits) {
  if (!parityJoinApplies(p)) return finished(ParityJoinStatus::NotApplicable);
  const ParityComponent component(p);
  ParityJoinResult result = search(component, limits);
  if (!result.x.empty() && !satisfies(p, result.x))
    return finished(ParityJoinStatus::NotApplicable);
  return result;
}

}  // namespace iastudio
