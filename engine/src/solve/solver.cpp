// The lexicographic interval-assignment solver (see solver.h for the method).

#include "iastudio/solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "common/deletion_filter.h"
#include "common/union_find.h"
#include "solve/ilp.h"
#include "solve/parity_join.h"
#include "solve/refutation.h"

namespace iastudio {

std::string solveStatusName(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal:
      return "optimal";
    case SolveStatus::Feasible:
      return "feasible-not-proved-optimal";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::TimeLimit:
      return "time-limit";
    case SolveStatus::Error:
      return "error";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTolerance = 1e-12;
constexpr double kLargestFinite = 1e300;  // a ratio bound that only excludes x <= 0
// Row terms below which a second thread costs more (tens of microseconds) than it saves.
constexpr size_t kParallelWork = 2000;

struct Box {
  double lo, hi;  // integers or infinities
  [[nodiscard]] bool empty() const { return lo > hi; }
};

/// {x : f(x) <= t}.
Box atMost(double g, double t) {
  return {std::ceil(g / t * (1 - kTolerance)), std::floor(g * t * (1 + kTolerance))};
}
/// {x : f(x) < t}.
Box below(double g, double t) {
  return {std::floor(g / t * (1 + kTolerance)) + 1, std::ceil(g * t * (1 - kTolerance)) - 1};
}
Box intersect(Box a, Box b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }

struct Count {
  double t;
  bool atLeast;  // counts f >= t (else f > t)
  int most;
};

/// Everything a component's answer depends on, exactly (doubles by their bits): its variables'
/// bounds and goals and its rows, in local numbering. Names do not matter.
std::string componentKey(const Problem& p, const std::vector<int>& vars,
                         const std::vector<int>& rows) {
  std::map<int, int> local;
  for (size_t k = 0; k < vars.size(); ++k) local[vars[k]] = static_cast<int>(k);
  std::ostringstream key;
  key << std::hexfloat;
  for (int j : vars) {
    const ProblemVariable& v = p.variables[static_cast<size_t>(j)];
    key << 'v' << (v.lo ? std::to_string(*v.lo) : "-") << ','
        << (v.hi ? std::to_string(*v.hi) : "-") << ',';
    if (v.goal) key << *v.goal;
    key << ';';
  }
  for (int r : rows) {
    const ProblemRow& row = p.rows[static_cast<size_t>(r)];
    key << 'r' << static_cast<int>(row.sense) << ',' << row.rhs;
    for (const auto& [j, a] : row.terms) key << ',' << local.at(j) << '*' << a;
    key << ';';
  }
  return key.str();
}

/// One independent part of the problem.
class ComponentSolver {
 public:
  ComponentSolver(const Problem& p, std::vector<int> vars, std::vector<int> rows,
                  Clock::time_point deadline, bool parityJoin)
      : p_(p),
        vars_(std::move(vars)),
        rows_(std::move(rows)),
        deadline_(deadline),
        parityJoin_(parityJoin) {
    for (size_t k = 0; k < vars_.size(); ++k) local_[vars_[k]] = static_cast<int>(k);
    for (size_t k = 0; k < vars_.size(); ++k)
      if (p_.variables[static_cast<size_t>(vars_[k])].goal) goals_.push_back(static_cast<int>(k));
  }

  SolveStatus status = SolveStatus::Error;
  std::vector<long> x;  // local
  bool solvedByJoin = false;
  bool skipped = false;  ///< not solved: another component is infeasible (no cache)

  /// Row terms: the work a component is.
  [[nodiscard]] size_t size() const {
    size_t terms = 0;
    for (int r : rows_) terms += p_.rows[static_cast<size_t>(r)].terms.size();
    return terms;
  }
  std::vector<int> conflictRows, conflictVariables;

  void run() {
    if (refuted(true)) return;
    if (parityJoin_) {
      ParityJoinResult joined = solveParityJoin(p_, vars_, rows_, deadline_);
      if (joined.status == ParityJoinStatus::Optimal) {
        x = std::move(joined.x);
        status = SolveStatus::Optimal;
        solvedByJoin = true;
        return;
      }
      if (joined.status == ParityJoinStatus::Infeasible) {
        status = SolveStatus::Infeasible;
        solvedByJoin = true;
        conflictRows = std::move(joined.conflictRows);
        conflictVariables = std::move(joined.conflictVariables);
        return;
      }
      if (joined.status == ParityJoinStatus::Stopped) {  // the general method goes on from it
        x = std::move(joined.x);
        status =
            goals_.empty() ? SolveStatus::Optimal : SolveStatus::Feasible;  // any point will do
        if (!goals_.empty()) levels();
        return;
      }
    }
    if (tryIdealPoint()) return;
    auto first = feasiblePoint(std::nullopt, {}, rows_);
    if (!first) {
      if (timedOut_) {
        status = SolveStatus::TimeLimit;
        return;
      }
      status = SolveStatus::Infeasible;
      explain();
      return;
    }
    x = *first;
    status = SolveStatus::Feasible;
    if (goals_.empty()) {
      status = SolveStatus::Optimal;
      return;
    }
    levels();
  }

  /// A quick exact refutation (refutation.h) of this component, when there is one.
  bool refuted(bool withElimination) {
    auto conflict =
        withElimination ? equalityConflict(p_, vars_, rows_) : singleRowConflict(p_, rows_);
    if (!conflict) return false;
    status = SolveStatus::Infeasible;
    conflictRows = std::move(conflict->rows);
    conflictVariables = std::move(conflict->variables);
    return true;
  }

 private:
  double goal(int k) const {
    return *p_.variables[static_cast<size_t>(vars_[static_cast<size_t>(k)])].goal;
  }
  Box bounds(int k) const {
    const ProblemVariable& v = p_.variables[static_cast<size_t>(vars_[static_cast<size_t>(k)])];
    return {v.lo ? static_cast<double>(*v.lo) : -kUnbounded,
            v.hi ? static_cast<double>(*v.hi) : kUnbounded};
  }
  bool late() const { return Clock::now() > deadline_; }
  double secondsLeft() const {
    return std::max(0.5, std::chrono::duration<double>(deadline_ - Clock::now()).count());
  }

  /// The base program: x (integer, bounds), the rows (even rows with their k >= 2), the cap.
  IlpModel base(std::optional<double> cap, const std::vector<int>& rows, bool relaxBounds = false,
                const std::set<int>& relaxed = {}) const {
    IlpModel m;
    for (size_t k = 0; k < vars_.size(); ++k) {
      Box b = bounds(static_cast<int>(k));
      if (relaxBounds && relaxed.count(static_cast<int>(k))) b = {-kUnbounded, kUnbounded};
      const ProblemVariable& v = p_.variables[static_cast<size_t>(vars_[k])];
      if (cap && v.goal) b = intersect(b, atMost(*v.goal, *cap));
      m.addColumn(b.lo, b.hi, true);
    }
    for (int r : rows) {
      const ProblemRow& row = p_.rows[static_cast<size_t>(r)];
      IlpRow out;
      for (const auto& [c, a] : row.terms)
        out.terms.push_back({local_.at(c), static_cast<double>(a)});
      const double rhs = static_cast<double>(row.rhs);
      switch (row.sense) {
        case Sense::Equal:
          out.lo = out.hi = rhs;
          break;
        case Sense::LessEqual:
          out.hi = rhs;
          break;
        case Sense::GreaterEqual:
          out.lo = rhs;
          break;
        case Sense::Even: {
          const int k = m.addColumn(2, kUnbounded, true);  // sum - rhs = 2k, k >= 2
          out.terms.push_back({k, -2});
          out.lo = out.hi = rhs;
          break;
        }
      }
      m.rows.push_back(out);
    }
    return m;
  }

  /// Adds "#{goal j : f_j (>= | >) t} <= most" with binaries; returns the binaries' columns.
  std::vector<int> addCount(IlpModel& m, const Count& c, double cap) const {
    std::vector<int> binaries;
    IlpRow sum;
    int forced = 0;
    for (int k : goals_) {
      const double g = goal(k);
      const Box capBox = intersect(bounds(k), atMost(g, cap));
      const Box keep =
          intersect(capBox, c.atLeast ? below(g, c.t) : atMost(g, c.t));  // not counted
      if (keep.empty()) {
        ++forced;
        continue;
      }
      if (keep.lo <= capBox.lo && keep.hi >= capBox.hi) continue;  // never counted
      const int y = m.addColumn(0, 1, true);
      binaries.push_back(y);
      sum.terms.push_back({y, 1});
      // y = 0 keeps x in `keep`; y = 1 lets it use the whole cap box.
      if (keep.lo > capBox.lo)
        m.rows.push_back({{{k, 1}, {y, keep.lo - capBox.lo}}, keep.lo, kUnbounded});
      if (keep.hi < capBox.hi)
        m.rows.push_back({{{k, 1}, {y, -(capBox.hi - keep.hi)}}, -kUnbounded, keep.hi});
    }
    sum.hi = c.most - forced;
    if (sum.terms.empty()) {
      if (forced > c.most) m.rows.push_back({{}, 1, 1});  // 0 = 1: infeasible
    } else {
      m.rows.push_back(sum);
    }
    return binaries;
  }

  std::optional<std::vector<long>> read(const IlpResult& r) const {
    if (r.status != IlpStatus::Optimal) return std::nullopt;
    std::vector<long> out(vars_.size());
    for (size_t k = 0; k < vars_.size(); ++k) out[k] = std::lround(r.x[k]);
    return out;
  }

  std::optional<std::vector<long>> feasiblePoint(std::optional<double> cap,
                                                 const std::vector<Count>& counts,
                                                 const std::vector<int>& rows) {
    IlpModel m = base(cap, rows);
    for (const Count& c : counts) addCount(m, c, *cap);
    const IlpResult r = solveIlp(m, secondsLeft());
    if (r.status == IlpStatus::TimeLimit) timedOut_ = true;
    return read(r);
  }

  bool tryIdealPoint() {
    std::vector<long> ideal(vars_.size(), 0);
    IlpModel m = base(std::nullopt, rows_);
    for (int k : goals_) {
      const double g = goal(k);
      const Box b = bounds(k);
      long best = 0;
      double bestF = kUnbounded;
      for (double candidate : {std::floor(g), std::ceil(g), b.lo, b.hi}) {
        if (std::isinf(candidate)) continue;
        const long v =
            static_cast<long>(std::clamp(candidate, std::max(b.lo, -1e15), std::min(b.hi, 1e15)));
        const double f = goalRatio(g, v);
        if (f < bestF - kTolerance || (std::abs(f - bestF) <= kTolerance && v < best))
          best = v, bestF = f;
      }
      ideal[static_cast<size_t>(k)] = best;
      m.lo[static_cast<size_t>(k)] = m.hi[static_cast<size_t>(k)] = static_cast<double>(best);
    }
    const auto point = read(solveIlp(m, secondsLeft()));
    if (!point) return false;
    x = *point;
    status = SolveStatus::Optimal;
    return true;
  }

  /// The goal variables' ratios at a point, decreasing.
  std::vector<double> sortedRatios(const std::vector<long>& point) const {
    std::vector<double> f;
    for (int k : goals_) f.push_back(goalRatio(goal(k), point[static_cast<size_t>(k)]));
    std::sort(f.begin(), f.end(), std::greater<>());
    return f;
  }

  /// Each goal variable's best ratio on its own, decreasing: entry i bounds entry i of any point's
  /// sorted ratios from below.
  std::vector<double> individualMinima() const {
    std::vector<double> m;
    for (int k : goals_) {
      const double g = goal(k);
      const Box b = bounds(k);
      double best = kUnbounded;
      for (double c : {std::floor(g), std::ceil(g), b.lo, b.hi})
        if (!std::isinf(c) && c >= b.lo && c <= b.hi)
          best = std::min(best, goalRatio(g, static_cast<long>(c)));
      m.push_back(best);
    }
    std::sort(m.begin(), m.end(), std::greater<>());
    return m;
  }

  void levels() {
    const std::vector<double> minima = individualMinima();
    double cap = sortedRatios(x).front();
    std::vector<Count> counts;
    size_t determined = 0;
    while (determined < goals_.size()) {
      if (late()) return;  // x stays the best point found: feasible
      // Feasible with the level at t: every f <= t (first level), or at most `determined` above t.
      auto test = [&](double t) {
        if (counts.empty()) return feasiblePoint(t, {}, rows_);
        std::vector<Count> with = counts;
        with.push_back({t, false, static_cast<int>(determined)});
        return feasiblePoint(cap, with, rows_);
      };
      // Start from the current point (feasible at its own level) and close in from both sides:
      // a feasible test lowers the level to the value its point actually has, an infeasible one
      // raises the lower bound; the level is proved when nothing just below it is feasible.
      std::vector<long> best = x;
      double level = sortedRatios(best)[determined];
      double lower = minima[determined];
      for (;;) {
        // An infinite level (a goal variable at x <= 0) first asks whether every ratio can be
        // finite: f <= 1e300 means x >= 1.
        const double justBelow = std::isinf(level) ? kLargestFinite : level * (1 - 1e-9);
        if (justBelow < lower * (1 - 1e-9)) break;  // the level meets its lower bound
        double t = lower > 0 ? std::sqrt(lower * level) : level / 2;
        if (t >= justBelow || level / std::max(lower, 1e-300) < 1 + 1e-6) t = justBelow;
        auto point = test(t);
        if (timedOut_) return;
        if (point) {
          best = *point;
          level = sortedRatios(best)[determined];
        } else {
          if (t == justBelow) break;
          lower = t;
        }
      }
      const double v = level;
      if (counts.empty())
        cap = v;
      else
        counts.push_back({v, false, static_cast<int>(determined)});
      // The fewest variables at this value.
      IlpModel m = base(cap, rows_);
      for (const Count& c : counts) addCount(m, c, cap);
      const std::vector<int> ys = addCount(m, {v, true, static_cast<int>(goals_.size())}, cap);
      for (int y : ys) m.objective.push_back({y, 1});
      const auto point = read(solveIlp(m, secondsLeft()));
      if (!point) {
        x = best;
        return;  // time limit: keep the best so far
      }
      x = *point;
      size_t atLevel = 0;
      for (double f : sortedRatios(x)) atLevel += f >= v * (1 - 1e-9);
      counts.push_back({v, true, static_cast<int>(atLevel)});
      determined = std::max(atLevel, determined + 1);
    }
    status = SolveStatus::Optimal;
  }

  /// An irreducible infeasible set: the rows (deletion_filter.h), then the bounds they need.
  void explain() {
    auto infeasibleWith = [&](const std::vector<int>& rows, const std::set<int>& relaxed) {
      return !read(solveIlp(base(std::nullopt, rows, true, relaxed), secondsLeft()));
    };
    const auto keepGoing = [&] { return !late(); };
    // Last rows first: the earliest (surface) rows, usually the plainest, are the ones kept.
    conflictRows = deletionFilter<int>(
        rows_, [&](const std::vector<int>& rows) { return infeasibleWith(rows, {}); }, keepGoing);
    // Only variables of the kept rows can take part; their bounds are tested first to last.
    std::set<int> inRows;
    for (int r : conflictRows)
      for (const auto& term : p_.rows[static_cast<size_t>(r)].terms)
        inRows.insert(local_.at(term.first));
    const std::vector<int> bounded(inRows.rbegin(), inRows.rend());
    const std::vector<int> needed = deletionFilter<int>(
        bounded,
        [&](const std::vector<int>& keep) {
          std::set<int> relaxed;
          for (size_t k = 0; k < vars_.size(); ++k) relaxed.insert(static_cast<int>(k));
          for (int k : keep) relaxed.erase(k);
          return infeasibleWith(conflictRows, relaxed);
        },
        keepGoing);
    for (auto k = needed.rbegin(); k != needed.rend(); ++k)
      conflictVariables.push_back(vars_[static_cast<size_t>(*k)]);
  }

  const Problem& p_;
  std::vector<int> vars_, rows_;
  Clock::time_point deadline_;
  std::map<int, int> local_;
  std::vector<int> goals_;
  bool parityJoin_;
  bool timedOut_ = false;
};

}  // namespace

SolveResult solveProblem(const Problem& p, const SolveOptions& options) {
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(
                                    std::chrono::duration<double>(options.timeLimitSeconds));
  SolveResult result;
  const size_t n = p.variables.size();
  // Components through shared rows.
  UnionFind byRows(n);
  for (const ProblemRow& r : p.rows)
    for (size_t t = 1; t < r.terms.size(); ++t)
      byRows.join(static_cast<size_t>(r.terms[t].first), static_cast<size_t>(r.terms[0].first));
  std::map<size_t, std::pair<std::vector<int>, std::vector<int>>> parts;
  for (size_t j = 0; j < n; ++j) parts[byRows.find(j)].first.push_back(static_cast<int>(j));
  std::vector<int> emptyRows;
  for (size_t r = 0; r < p.rows.size(); ++r) {
    if (p.rows[r].terms.empty()) {
      emptyRows.push_back(static_cast<int>(r));
      continue;
    }
    parts[byRows.find(static_cast<size_t>(p.rows[r].terms[0].first))].second.push_back(
        static_cast<int>(r));
  }
  // A row without terms reads 0 (sense) rhs.
  for (int r : emptyRows) {
    const ProblemRow& row = p.rows[static_cast<size_t>(r)];
    if (!senseHolds(row.sense, 0, row.rhs)) result.conflictRows.push_back(r);
  }
  std::vector<std::unique_ptr<ComponentSolver>> solvers;
  std::vector<std::string> keys;
  std::vector<size_t> toSolve;
  for (auto& [root, part] : parts) {
    solvers.push_back(std::make_unique<ComponentSolver>(p, part.first, part.second, deadline,
                                                        options.parityJoin));
    if (!options.cache) {
      toSolve.push_back(solvers.size() - 1);
      continue;
    }
    keys.push_back(componentKey(p, part.first, part.second));
    if (auto x = options.cache->find(keys.back())) {
      solvers.back()->status = SolveStatus::Optimal;
      solvers.back()->x = std::move(*x);
      ++result.componentsReused;
    } else {
      toSolve.push_back(solvers.size() - 1);
    }
  }
  result.components = static_cast<int>(solvers.size());
  // A row that refutes itself makes the whole problem infeasible: nothing else is solved, unless
  // a cache keeps the other components for the next edit.
  std::vector<size_t> unrefuted;
  for (size_t i : toSolve)
    if (!solvers[i]->refuted(false)) unrefuted.push_back(i);
  if (unrefuted.size() < toSolve.size()) {
    if (!options.cache)
      for (size_t i : unrefuted) solvers[i]->skipped = true;
    toSolve = options.cache ? unrefuted : std::vector<size_t>{};
  }
  // Solve the components on a few threads, when there is enough work to share.
  size_t work = 0;
  for (size_t i : toSolve) work += solvers[i]->size();
  std::atomic<size_t> next{0};
  // Once a component is infeasible so is the problem: without a cache the ones not started yet
  // are skipped; with one (interactive editing) they are solved and kept for the next edit.
  std::atomic<bool> infeasible{false};
  auto worker = [&] {
    for (size_t i; (i = next++) < toSolve.size();) {
      ComponentSolver& s = *solvers[toSolve[i]];
      if (infeasible) {
        s.skipped = true;
        continue;
      }
      s.run();
      if (s.status == SolveStatus::Infeasible && !options.cache) infeasible = true;
    }
  };
  std::vector<std::future<void>> threads;
  const auto helpers =
      work < kParallelWork
          ? 1
          : std::min<size_t>(static_cast<size_t>(std::max(1, options.threads)), toSolve.size());
  for (size_t t = 1; t < helpers; ++t) threads.push_back(std::async(std::launch::async, worker));
  worker();
  for (auto& t : threads) t.get();
  if (options.cache)
    for (size_t i : toSolve)
      if (solvers[i]->status == SolveStatus::Optimal) options.cache->store(keys[i], solvers[i]->x);

  result.x.assign(n, 0);
  SolveStatus status = result.conflictRows.empty() ? SolveStatus::Optimal : SolveStatus::Infeasible;
  auto worse = [](SolveStatus a, SolveStatus b) {
    auto rank = [](SolveStatus s) {
      switch (s) {
        case SolveStatus::Optimal:
          return 0;
        case SolveStatus::Feasible:
          return 1;
        case SolveStatus::TimeLimit:
          return 2;
        case SolveStatus::Infeasible:
          return 3;
        case SolveStatus::Error:
          return 4;
      }
      return 4;
    };
    return rank(a) >= rank(b) ? a : b;
  };
  size_t index = 0;
  for (auto& [root, part] : parts) {
    ComponentSolver& s = *solvers[index++];
    if (s.skipped) continue;
    status = worse(status, s.status);
    result.componentsJoined += s.solvedByJoin;
    if (s.status == SolveStatus::Infeasible) {
      result.conflictRows.insert(result.conflictRows.end(), s.conflictRows.begin(),
                                 s.conflictRows.end());
      result.conflictVariables.insert(result.conflictVariables.end(), s.conflictVariables.begin(),
                                      s.conflictVariables.end());
    }
    for (size_t k = 0; k < part.first.size() && k < s.x.size(); ++k)
      result.x[static_cast<size_t>(part.first[k])] = s.x[k];
  }
  if (status == SolveStatus::TimeLimit &&
      std::any_of(solvers.begin(), solvers.end(),
                  [](const auto& s) { return s->status == SolveStatus::Feasible; }))
    status = SolveStatus::Feasible;
  result.status = status;
  if (status == SolveStatus::Infeasible) {
    result.x.clear();
    std::sort(result.conflictRows.begin(), result.conflictRows.end());
    std::sort(result.conflictVariables.begin(), result.conflictVariables.end());
    for (int r : result.conflictRows)
      result.explanation += p.rows[static_cast<size_t>(r)].name + "\n";
    for (int j : result.conflictVariables) {
      const ProblemVariable& v = p.variables[static_cast<size_t>(j)];
      result.explanation += v.name + " bounds [" + (v.lo ? std::to_string(*v.lo) : "-inf") + ", " +
                            (v.hi ? std::to_string(*v.hi) : "inf") + "]\n";
    }
  } else if (!result.x.empty()) {
    result.ratios = ratioVector(p, result.x);
  }
  result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace iastudio
