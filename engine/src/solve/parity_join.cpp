// The exact T-join solve of parity-only components (parity_join.h says why it is exact).

#include "solve/parity_join.h"

#include "common/deletion_filter.h"

// LEMON's blossom data is copied before all its fields are set; GCC reports that where the
// template is instantiated, here, although the header is a system one.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <lemon/list_graph.h>
#include <lemon/matching.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <boost/multiprecision/cpp_int.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <tuple>
#include <utility>

namespace iastudio {

namespace {

namespace mp = boost::multiprecision;

// Far from overflow when a value moves by one or is multiplied by a small coefficient.
constexpr long kNoLower = std::numeric_limits<long>::min() / 4;
constexpr long kNoUpper = std::numeric_limits<long>::max() / 4;
// The shortest-path trees kept for the matching: |T| x nodes entries (two ints each).
constexpr size_t kMaxTreeEntries = 20'000'000;
// Branch-and-bound nodes on the rows' ranges before the general method takes over.
constexpr int kMaxNodes = 5000;

long floorDiv(long a, long b) {
  const long q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}
long ceilDiv(long a, long b) { return -floorDiv(-a, b); }

/// A row as parity asks it: the sum s of its terms other than the slack must be = rhs (mod 2)
/// and lie in [lo, hi] (k >= 2 for `even` rows, the slack's bounds for CUBIT's form).
struct ParityRow {
  std::vector<std::pair<int, long>> terms;  ///< local columns, the slack left out
  long rhs = 0;
  long lo = kNoLower, hi = kNoUpper;
  int slack = -1;  ///< local column of e in "s + a e = rhs", or -1 for an `even` row
  long slackCoefficient = 0;
  bool asBound = false;  ///< over one variable: read as its bounds and parity instead
};

/// A variable's best value and its best value of the other parity.
struct Choice {
  long best = 0, other = 0;
  bool possible = true;  ///< some value in the bounds has the parity asked for
  bool canMove = false;
  double fBest = 1, fOther = 1;
  bool hasGoal = false;
  std::vector<int> parityRows;  ///< rows where its coefficient is odd (at most two)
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

/// The variables to move: a minimum-cost T-join, or nullopt when none exists.
template <class Weight>
std::optional<std::vector<char>> minimumJoin(const Graph& graph,
                                             const std::vector<mp::cpp_int>& exactCost,
                                             const std::vector<int>& terminals) {
  std::vector<Weight> cost(exactCost.size());
  for (size_t k = 0; k < cost.size(); ++k) cost[k] = toWeight<Weight>(exactCost[k]);
  const size_t t = terminals.size(), nodes = graph.size();
  std::vector<int> terminalIndex(nodes, -1);
  for (size_t i = 0; i < t; ++i)
    terminalIndex[static_cast<size_t>(terminals[i])] = static_cast<int>(i);
  // Dijkstra from every terminal (costs are >= 0), stopping once every terminal is settled.
  std::vector<std::vector<int>> viaVariable(t, std::vector<int>(nodes, -1));
  std::vector<std::vector<int>> viaNode(t, std::vector<int>(nodes, -1));
  std::vector<std::vector<std::optional<Weight>>> between(t, std::vector<std::optional<Weight>>(t));
  for (size_t i = 0; i < t; ++i) {
    std::vector<std::optional<Weight>> dist(nodes);
    std::vector<char> done(nodes, 0);
    using Item = std::pair<Weight, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    dist[static_cast<size_t>(terminals[i])] = Weight(0);
    queue.push({Weight(0), terminals[i]});
    size_t settled = 0;
    while (!queue.empty() && settled < t) {
      const auto [d, u] = queue.top();
      queue.pop();
      if (done[static_cast<size_t>(u)]) continue;
      done[static_cast<size_t>(u)] = 1;
      if (const int j = terminalIndex[static_cast<size_t>(u)]; j >= 0) {
        between[i][static_cast<size_t>(j)] = d;
        ++settled;
      }
      for (const Arc& a : graph[static_cast<size_t>(u)]) {
        const Weight next = d + cost[static_cast<size_t>(a.variable)];
        std::optional<Weight>& known = dist[static_cast<size_t>(a.to)];
        if (known && *known <= next) continue;
        known = next;
        viaVariable[i][static_cast<size_t>(a.to)] = a.variable;
        viaNode[i][static_cast<size_t>(a.to)] = u;
        queue.push({next, a.to});
      }
    }
  }
  // The cheapest pairing of the terminals (maximum weight of the negated distances).
  lemon::ListGraph pairs;
  std::vector<lemon::ListGraph::Node> node(t);
  for (size_t i = 0; i < t; ++i) node[i] = pairs.addNode();
  lemon::ListGraph::EdgeMap<Weight> weight(pairs);
  for (size_t i = 0; i < t; ++i)
    for (size_t j = i + 1; j < t; ++j)
      if (between[i][j]) weight[pairs.addEdge(node[i], node[j])] = -*between[i][j];
  lemon::MaxWeightedPerfectMatching<lemon::ListGraph, lemon::ListGraph::EdgeMap<Weight>> matching(
      pairs, weight);
  if (!matching.run()) return std::nullopt;  // some terminal cannot be paired: parity fails
  std::vector<char> moves(cost.size(), 0);
  for (size_t i = 0; i < t; ++i) {
    const auto j = static_cast<size_t>(pairs.id(matching.mate(node[i])));
    if (j < i) continue;
    // The path of terminal i's tree back from terminal j; overlapping paths cancel.
    for (int u = terminals[j]; u != terminals[i]; u = viaNode[i][static_cast<size_t>(u)])
      moves[static_cast<size_t>(viaVariable[i][static_cast<size_t>(u)])] ^= 1;
  }
  return moves;
}

/// Reads the component's rows in parity form; nullopt when one is of another kind.
std::optional<std::vector<ParityRow>> parityRows(const Problem& p, const std::vector<int>& rowIds,
                                                 const std::map<int, int>& local,
                                                 const std::vector<long>& lo,
                                                 const std::vector<long>& hi) {
  std::vector<int> uses(lo.size(), 0);
  for (int r : rowIds)
    for (const auto& term : p.rows[static_cast<size_t>(r)].terms)
      ++uses[static_cast<size_t>(local.at(term.first))];
  std::vector<ParityRow> rows;
  for (int r : rowIds) {
    const ProblemRow& row = p.rows[static_cast<size_t>(r)];
    ParityRow out;
    out.rhs = row.rhs;
    if (row.sense == Sense::Even) {
      out.lo = row.rhs + 4;
    } else if (row.sense == Sense::Equal) {
      for (const auto& [j, a] : row.terms) {
        const int k = local.at(j);
        if (std::abs(a) == 2 && !p.variables[static_cast<size_t>(j)].goal &&
            uses[static_cast<size_t>(k)] == 1) {
          out.slack = k, out.slackCoefficient = a;
          break;
        }
      }
      if (out.slack < 0) return std::nullopt;
      // s = rhs - a e with e in its bounds.
      const long a = out.slackCoefficient;
      const long eLo = lo[static_cast<size_t>(out.slack)], eHi = hi[static_cast<size_t>(out.slack)];
      const long atLo = eLo == kNoLower ? (a > 0 ? kNoUpper : kNoLower) : row.rhs - a * eLo;
      const long atHi = eHi == kNoUpper ? (a > 0 ? kNoLower : kNoUpper) : row.rhs - a * eHi;
      out.lo = std::min(atLo, atHi), out.hi = std::max(atLo, atHi);
    } else {
      return std::nullopt;
    }
    for (const auto& [j, a] : row.terms)
      if (local.at(j) != out.slack) out.terms.push_back({local.at(j), a});
    rows.push_back(std::move(out));
  }
  return rows;
}

/// The best value in [lo, hi] and the best of the other parity (the ratio is unimodal).
/// `parity`: -1 any, 0 or 1 the one a single-variable row asks for, 2 two rows disagree.
Choice choose(const std::optional<double>& goal, long lo, long hi, int parity) {
  Choice c;
  auto better = [&](long a, long b) {  // a strictly better than b, ties to the smaller value
    const double fa = goalRatio(*goal, a), fb = goalRatio(*goal, b);
    return fa < fb || (fa == fb && a < b);
  };
  if (goal) {
    c.hasGoal = true;
    c.best = std::clamp(static_cast<long>(std::floor(*goal)), lo, hi);
    const long up = std::clamp(static_cast<long>(std::ceil(*goal)), lo, hi);
    if (better(up, c.best)) c.best = up;
  } else {
    c.best = std::clamp(0L, lo, hi);
  }
  if (parity >= 0) {  // the best value of that parity, fixed: the variable is no edge
    if (parity < 2 && (c.best & 1L) != parity) {
      const long down = c.best - 1, up = c.best + 1;
      const bool downOk = down >= lo, upOk = up <= hi;
      c.possible = downOk || upOk;
      c.best = !upOk || (downOk && (!goal || !better(up, down))) ? down : up;
    }
    c.possible = c.possible && parity < 2;
    if (goal) c.fBest = c.fOther = goalRatio(*goal, c.best);
    return c;
  }
  for (long v : {c.best - 1, c.best + 1}) {
    if (v < lo || v > hi) continue;
    if (!c.canMove || (goal && better(v, c.other))) c.other = v;
    c.canMove = true;
  }
  if (goal) c.fBest = goalRatio(*goal, c.best), c.fOther = goalRatio(*goal, c.other);
  return c;
}

long rowSum(const ParityRow& row, const std::vector<long>& x) {
  long s = 0;
  for (const auto& [k, a] : row.terms) s += a * x[static_cast<size_t>(k)];
  return s;
}

/// The parity relaxation at some bounds: its optimum, or a proof that no point has the rows'
/// parities, or too large to solve here.
struct Relaxation {
  enum class Kind { Point, NoParity, TooLarge } kind = Kind::TooLarge;
  std::vector<long> x;
};

/// The component in parity form, and its parity relaxation solved exactly for any bounds.
class ParityComponent {
 public:
  std::vector<ParityRow> rows;
  std::vector<std::optional<double>> goal;
  std::vector<long> lo, hi;               ///< with the bounds that single-variable rows imply
  std::vector<std::vector<int>> oddRows;  ///< per variable: rows where its coefficient is odd
  std::vector<int> parity;                ///< per variable: see choose()
  std::vector<char> isSlack;

  /// The lexicographic optimum of the parity rows alone within [lo, hi] (the rows' ranges are
  /// left out).
  [[nodiscard]] Relaxation relax(const std::vector<long>& low,
                                 const std::vector<long>& high) const {
    const size_t n = goal.size();
    std::vector<Choice> choice(n);
    for (size_t k = 0; k < n; ++k) {
      if (isSlack[k]) continue;
      if (low[k] > high[k]) return {Relaxation::Kind::NoParity, {}};
      choice[k] = choose(goal[k], low[k], high[k], parity[k]);
      if (!choice[k].possible) return {Relaxation::Kind::NoParity, {}};
    }
    // Weights per distinct ratio, smallest first: W[l] exceeds every sum of lower levels'
    // possible count changes, so sum W(level(f_j)) orders points as their ratio vectors do.
    std::vector<double> levels;
    for (const Choice& c : choice)
      if (c.hasGoal && c.canMove) levels.push_back(c.fBest), levels.push_back(c.fOther);
    std::sort(levels.begin(), levels.end());
    levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
    auto level = [&](double f) {
      return static_cast<size_t>(std::lower_bound(levels.begin(), levels.end(), f) -
                                 levels.begin());
    };
    std::vector<long> changes(levels.size(), 0);
    for (const Choice& c : choice)
      if (c.hasGoal && c.canMove) ++changes[level(c.fBest)], ++changes[level(c.fOther)];
    std::vector<mp::cpp_int> weightOf(levels.size());
    mp::cpp_int total = 0;
    for (size_t l = 0; l < levels.size(); ++l) {
      weightOf[l] = total + 1;
      total += changes[l] * weightOf[l];
    }
    // Moving variables are edges between their odd rows, or to the free node.
    std::vector<mp::cpp_int> cost(n, 0);
    const size_t freeNode = rows.size();
    Graph graph(rows.size() + 1);
    for (size_t k = 0; k < n; ++k) {
      const Choice& c = choice[k];
      if (!c.canMove || oddRows[k].empty()) continue;
      if (c.hasGoal) cost[k] = weightOf[level(c.fOther)] - weightOf[level(c.fBest)];
      const auto a = static_cast<size_t>(oddRows[k][0]);
      const size_t b = oddRows[k].size() == 2 ? static_cast<size_t>(oddRows[k][1]) : freeNode;
      graph[a].push_back({static_cast<int>(b), static_cast<int>(k)});
      graph[b].push_back({static_cast<int>(a), static_cast<int>(k)});
    }
    std::vector<long> x(n, 0);
    for (size_t k = 0; k < n; ++k) x[k] = choice[k].best;
    std::vector<int> terminals;
    for (size_t r = 0; r < rows.size(); ++r)
      if (!rows[r].asBound && ((rowSum(rows[r], x) - rows[r].rhs) & 1L) != 0)
        terminals.push_back(static_cast<int>(r));
    if (terminals.size() % 2 == 1) terminals.push_back(static_cast<int>(freeNode));
    if (!terminals.empty()) {
      if (terminals.size() * graph.size() > kMaxTreeEntries) return {};
      // Room for a matching's total (|T|/2 paths, none above `total`), LEMON's dual scale 4, sign.
      const size_t bits = mp::msb(total + 1) + 1 + mp::msb(mp::cpp_int(terminals.size())) + 8;
      if (bits > 511) return {};
      std::optional<std::vector<char>> moves;
      if (bits <= 63)
        moves = minimumJoin<long long>(graph, cost, terminals);
      else if (bits <= 127)
        moves = minimumJoin<mp::int128_t>(graph, cost, terminals);
      else if (bits <= 255)
        moves = minimumJoin<mp::int256_t>(graph, cost, terminals);
      else
        moves = minimumJoin<mp::int512_t>(graph, cost, terminals);
      if (!moves) return {Relaxation::Kind::NoParity, {}};
      for (size_t k = 0; k < n; ++k)
        if ((*moves)[k]) x[k] = choice[k].other;
    }
    for (const ParityRow& row : rows)
      if (row.slack >= 0)
        x[static_cast<size_t>(row.slack)] = (row.rhs - rowSum(row, x)) / row.slackCoefficient;
    return {Relaxation::Kind::Point, std::move(x)};
  }

  /// Every row (parity and range) and every bound at x: the last word before a point leaves.
  [[nodiscard]] bool holds(const std::vector<long>& x) const {
    for (const ParityRow& row : rows) {
      const long s = rowSum(row, x);
      if (s < row.lo || s > row.hi || ((s - row.rhs) & 1L) != 0) return false;
    }
    for (size_t k = 0; k < x.size(); ++k)
      if (!isSlack[k] && (x[k] < lo[k] || x[k] > hi[k])) return false;
    return true;
  }

  /// A row whose sum leaves its range at x, or -1.
  [[nodiscard]] int violatedRow(const std::vector<long>& x) const {
    for (size_t r = 0; r < rows.size(); ++r) {
      const long s = rowSum(rows[r], x);
      if (s < rows[r].lo || s > rows[r].hi) return static_cast<int>(r);
    }
    return -1;
  }

  /// The goal variables' ratios, decreasing: the order in which points compare.
  [[nodiscard]] std::vector<double> ratios(const std::vector<long>& x) const {
    std::vector<double> f;
    for (size_t k = 0; k < goal.size(); ++k)
      if (goal[k]) f.push_back(goalRatio(*goal[k], x[k]));
    std::sort(f.begin(), f.end(), std::greater<>());
    return f;
  }
};

/// Reads the component; nullopt when a row is not a parity row or a variable is odd in more
/// than two of them.
std::optional<ParityComponent> readComponent(const Problem& p, const std::vector<int>& vars,
                                             const std::vector<int>& rowIds,
                                             const std::vector<char>& unbounded = {}) {
  const size_t n = vars.size();
  ParityComponent c;
  std::map<int, int> local;
  c.lo.resize(n), c.hi.resize(n), c.goal.resize(n);
  for (size_t k = 0; k < n; ++k) {
    local[vars[k]] = static_cast<int>(k);
    const ProblemVariable& v = p.variables[static_cast<size_t>(vars[k])];
    c.lo[k] = v.lo.value_or(kNoLower), c.hi[k] = v.hi.value_or(kNoUpper), c.goal[k] = v.goal;
    if (!unbounded.empty() && unbounded[k]) c.lo[k] = kNoLower, c.hi[k] = kNoUpper;
  }
  auto rows = parityRows(p, rowIds, local, c.lo, c.hi);
  if (!rows) return std::nullopt;
  c.rows = std::move(*rows);
  c.isSlack.assign(n, 0);
  c.oddRows.resize(n);
  c.parity.assign(n, -1);
  for (size_t r = 0; r < c.rows.size(); ++r) {
    ParityRow& row = c.rows[r];
    if (row.slack >= 0) c.isSlack[static_cast<size_t>(row.slack)] = 1;
    if (row.terms.size() == 1) {
      // A row over one variable is its bounds and, for an odd coefficient, its parity (exact:
      // no point is lost), so that two such rows on one curve do not make a hyperedge.
      row.asBound = true;
      const auto [k, a] = row.terms[0];
      long& low = c.lo[static_cast<size_t>(k)];
      long& high = c.hi[static_cast<size_t>(k)];
      if (row.lo != kNoLower)
        a > 0 ? low = std::max(low, ceilDiv(row.lo, a))
              : high = std::min(high, floorDiv(row.lo, a));
      if (row.hi != kNoUpper)
        a > 0 ? high = std::min(high, floorDiv(row.hi, a))
              : low = std::max(low, ceilDiv(row.hi, a));
      int& asked = c.parity[static_cast<size_t>(k)];
      const int wanted = static_cast<int>(row.rhs & 1L);
      if (a % 2 != 0)
        asked = asked < 0 || asked == wanted ? wanted : 2;
      else if (wanted != 0)
        asked = 2;  // an even multiple is never odd
      continue;
    }
    for (const auto& [k, a] : row.terms) {
      std::vector<int>& odd = c.oddRows[static_cast<size_t>(k)];
      if (a % 2 != 0) odd.push_back(static_cast<int>(r));
      if (odd.size() > 2) return std::nullopt;  // a hyperedge: the general method's case
    }
  }
  return c;
}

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

/// The component's optimum: its parity relaxation, then branch and bound on the rows' ranges.
/// Best first on the relaxations' ratio vectors (lower bounds of their subtrees), so the first
/// node whose relaxation keeps every range is optimal; a range-feasible child is an incumbent that
/// prunes every node not better than it. Infeasible when the root has no point with the rows'
/// parities or the tree runs out without a point: both are proofs.
ParityJoinResult search(const ParityComponent& c, std::chrono::steady_clock::time_point deadline) {
  std::priority_queue<Node, std::vector<Node>, WorseNode> open;
  std::optional<Node> incumbent;
  bool tooLarge = false;
  auto consider = [&](Node node) {
    std::vector<long> lo = c.lo, hi = c.hi;
    for (const auto& [k, l, h] : node.bounds)
      lo[static_cast<size_t>(k)] = l, hi[static_cast<size_t>(k)] = h;
    Relaxation relaxed = c.relax(lo, hi);
    if (relaxed.kind == Relaxation::Kind::TooLarge) tooLarge = true;
    if (relaxed.kind != Relaxation::Kind::Point) return;
    node.x = std::move(relaxed.x);
    node.f = c.ratios(node.x);
    if (incumbent && node.f >= incumbent->f) return;
    if (c.violatedRow(node.x) < 0)
      incumbent = std::move(node);
    else
      open.push(std::move(node));
  };
  if (c.relax(c.lo, c.hi).kind == Relaxation::Kind::NoParity)
    return finished(ParityJoinStatus::Infeasible);
  consider({});
  for (int explored = 0; !open.empty() && !tooLarge; ++explored) {
    if (incumbent && open.top().f >= incumbent->f) break;
    if (explored >= kMaxNodes || std::chrono::steady_clock::now() > deadline)
      return incumbent ? finished(ParityJoinStatus::Stopped, incumbent->x)
                       : finished(ParityJoinStatus::NoPoint);
    Node node = open.top();
    open.pop();
    // Row r's sum is out of range: some variable must move it back. Child i moves the i-th
    // candidate by at least one and forbids the earlier candidates to: the children partition
    // the node (none moving leaves the row out of range).
    const auto& row = c.rows[static_cast<size_t>(c.violatedRow(node.x))];
    const bool raise = rowSum(row, node.x) < row.lo;
    std::vector<std::tuple<int, long, long>> held;
    auto bound = [&](int k, bool low) {
      long l = c.lo[static_cast<size_t>(k)], h = c.hi[static_cast<size_t>(k)];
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
  if (!incumbent) return finished(ParityJoinStatus::Infeasible);
  return finished(ParityJoinStatus::Optimal, incumbent->x);
}

/// Deletion filter with this method as the oracle (each test a join or a small tree, not an
/// integer program): the rows, then the bounds, that still have no point. A test that cannot
/// decide keeps its row or bound, so what is kept is always infeasible.
void explain(const Problem& p, const std::vector<int>& vars, const std::vector<int>& rowIds,
             std::chrono::steady_clock::time_point deadline, ParityJoinResult& out) {
  auto infeasible = [&](const std::vector<int>& rows, const std::vector<char>& unbounded) {
    const auto c = readComponent(p, vars, rows, unbounded);
    return c && search(*c, deadline).status == ParityJoinStatus::Infeasible;
  };
  const std::vector<char> allBounded(vars.size(), 0);
  out.conflictRows = deletionFilter<int>(
      rowIds, [&](const std::vector<int>& rows) { return infeasible(rows, allBounded); });
  // Bounds, first to last: a variable's bounds are dropped when the rows stay infeasible.
  std::vector<int> order(vars.size());
  for (size_t k = 0; k < vars.size(); ++k) order[k] = static_cast<int>(vars.size() - 1 - k);
  const std::vector<int> needed = deletionFilter<int>(order, [&](const std::vector<int>& keep) {
    std::vector<char> unbounded(vars.size(), 1);
    for (int k : keep) unbounded[static_cast<size_t>(k)] = 0;
    return infeasible(out.conflictRows, unbounded);
  });
  for (auto k = needed.rbegin(); k != needed.rend(); ++k)
    out.conflictVariables.push_back(vars[static_cast<size_t>(*k)]);
}

}  // namespace

ParityJoinResult solveParityJoin(const Problem& p, const std::vector<int>& vars,
                                 const std::vector<int>& rowIds,
                                 std::chrono::steady_clock::time_point deadline) {
  const auto component = readComponent(p, vars, rowIds);
  if (!component) return finished(ParityJoinStatus::NotApplicable);
  ParityJoinResult result = search(*component, deadline);
  if (result.status == ParityJoinStatus::Infeasible) explain(p, vars, rowIds, deadline, result);
  if (!result.x.empty() && !component->holds(result.x))
    return finished(ParityJoinStatus::NotApplicable);
  return result;
}

}  // namespace iastudio
