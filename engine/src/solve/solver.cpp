// The solver's facade: presolve, components with time shares on a few threads, the cache, the
// independent check of the answer and the explanation of infeasible parts (solver.h).

#include "iastudio/solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <mutex>
#include <numeric>
#include <sstream>

#include "common/union_find.h"
#include "solve/component_solver.h"
#include "solve/goal_ratios.h"
#include "solve/infeasibility.h"
#include "solve/presolve.h"
#include "solve/row_components.h"
#include "solve/solver_trace.h"

namespace iastudio {

std::string solveStatusName(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal:
      return "optimal";
    case SolveStatus::Feasible:
      return "feasible-not-proved-optimal";
    case SolveStatus::Infeasible:
      return "infeasible";
    case SolveStatus::NoSolutionInTime:
      return "no-solution-in-time";
    case SolveStatus::Error:
      return "error";
  }
  return "?";
}

std::string PresolveReport::text() const {
  PresolveSizes s;
  s.variables = variables, s.rows = rows, s.classes = classes, s.rowsLeft = rowsLeft;
  s.merged = merged, s.fixed = fixed, s.slacks = slacks, s.singletonRows = rowsToBounds;
  s.duplicateRows = duplicateRows, s.satisfiedRows = satisfiedRows, s.capped = capped;
  return describe(s);
}

namespace {

// The documented input range: no sum of products can come near 64 bits, let alone 128.
constexpr long kLargestCoefficient = 1L << 31;
constexpr long kLargestValue = 1L << 40;
// Row terms below which a second thread costs more than it saves.
constexpr size_t kParallelWork = 2000;
// Pieces this large are not presolved once the deadline has passed (Solver::run).
constexpr size_t kLargePieceRows = 1024;

std::string outOfRange(const Problem& p) {
  for (size_t j = 0; j < p.variables.size(); ++j) {
    const ProblemVariable& v = p.variables[j];
    for (const auto& b : {v.lo, v.hi})
      if (b && (*b > kLargestValue || *b < -kLargestValue))
        return v.name + ": bound " + std::to_string(*b) + " outside +-2^40";
    if (v.goal && !(std::isfinite(*v.goal) && *v.goal > 0))
      return v.name + ": goal must be a positive number";
  }
  for (const ProblemRow& r : p.rows) {
    if (r.rhs > kLargestValue || r.rhs < -kLargestValue)
      return r.name + ": right-hand side " + std::to_string(r.rhs) + " outside +-2^40";
    for (const auto& [j, a] : r.terms) {
      if (j < 0 || j >= static_cast<int>(p.variables.size()))
        return r.name + ": column " + std::to_string(j) + " does not exist";
      if (a > kLargestCoefficient || a < -kLargestCoefficient)
        return r.name + ": coefficient " + std::to_string(a) + " outside +-2^31";
    }
  }
  return "";
}

/// Everything a component's answer depends on, exactly (doubles by their bits).
std::string componentKey(const SearchProblem& c) {
  std::ostringstream key;
  key << std::hexfloat;
  for (const SearchVariable& v : c.vars) {
    key << 'v' << v.lo << ',' << v.hi << ',' << v.parity;
    for (const GoalMember& g : v.goals) key << ',' << g.goal << '*' << g.scale << '+' << g.offset;
    key << ';';
  }
  for (const SearchRow& r : c.rows) {
    key << 'r' << r.lo << ',' << r.hi << ',' << r.even << r.residue;
    for (const auto& [k, a] : r.terms) key << ',' << k << '*' << a;
    key << ';';
  }
  return key.str();
}

std::string columnsName(const Problem& p, const std::vector<int>& columns) {
  std::string text;
  for (size_t i = 0; i < columns.size() && i < 4; ++i)
    text += (i ? ", " : "") + p.variables[static_cast<size_t>(columns[i])].name;
  if (columns.size() > 4) text += ", ...";
  return text + " (" + std::to_string(columns.size()) + " variables)";
}

/// Trace level 1: when a step of the whole solve ended, counted from `start`.
void traceStep(const char* step, SolveClock::time_point start) {
  if (solverTraceLevel() < 1) return;
  std::fprintf(stderr, "solver: %s done at %.2f ms\n", step,
               std::chrono::duration<double, std::milli>(SolveClock::now() - start).count());
}

/// One connected part of the problem (through its rows), presolved on its own: a contradiction
/// found by presolve stays local, and the cache keeps the other parts.
struct Piece {
  Problem problem;           // its columns and rows, renumbered
  std::vector<int> columns;  // problem column of each local column
  std::vector<int> rows;     // problem row of each local row
  Presolved pre;
  bool infeasible = false;  // proved, by presolve or by a part's search
};

/// A component after presolve: the unit of search.
struct Part {
  size_t piece = 0;
  std::vector<int> vars, rows;  // indices into the piece's presolved problem
  SearchProblem local;
  std::vector<int> columns;  // problem columns
  size_t size = 0;
  std::string key;
  ComponentOutcome outcome;
  ComponentReport report;
  bool done = false;
  bool unsolvable = false;  // its piece was not presolved in time
};

class Solver {
 public:
  Solver(const Problem& p, const SolveOptions& o) : p_(p), o_(o), start_(SolveClock::now()) {
    double seconds = o.timeLimitSeconds;
    if (!(seconds >= 0)) seconds = 0;  // NaN and negatives: no time at all
    seconds = std::min(seconds, 1e7);  // beyond 115 days is "no limit" in practice
    deadline_ = start_ + std::chrono::duration_cast<SolveClock::duration>(
                             std::chrono::duration<double>(seconds));
  }

  SolveResult run() {
    if (const std::string bad = outOfRange(p_); !bad.empty()) {
      result_.status = SolveStatus::Error;
      result_.explanation = bad + "\n";
      return finish();
    }
    cut();
    traceStep("cut", start_);
    SearchLimits limits;
    limits.deadline = deadline_;
    limits.interrupt = o_.interrupt;
    for (size_t i = 0; i < pieces_.size(); ++i) {
      Piece& piece = pieces_[i];
      // Past the deadline a large piece is not begun (its set-up alone is tens of milliseconds
      // on 100,000 rows); small ones are, as presolve looks at the clock every 1,024 rows only.
      if (piece.problem.rows.size() >= kLargePieceRows && limits.stop()) {
        piece.pre.stopped = true;
        unpresolved(i);
        continue;
      }
      piece.pre = presolve(piece.problem, &limits);
      if (piece.pre.stopped) {
        unpresolved(i);
        continue;
      }
      add(piece.pre.sizes);
      if (piece.pre.infeasible) {
        piece.infeasible = true;
        if (!o_.cache) break;  // the answer is "infeasible" whatever the other pieces hold
        continue;
      }
      split(i);
    }
    traceStep("presolve", start_);
    solveParts();
    traceStep("parts", start_);
    assemble();
    traceStep("assemble", start_);
    return finish();
  }

 private:
  /// The problem's connected pieces through its rows (a row without terms is a piece alone).
  void cut() {
    const size_t n = p_.variables.size();
    UnionFind byRows(n);
    for (const ProblemRow& r : p_.rows)
      for (size_t t = 1; t < r.terms.size(); ++t)
        byRows.join(static_cast<size_t>(r.terms[0].first), static_cast<size_t>(r.terms[t].first));
    // Each variable's piece, numbered in the order of their first variables (a vector, not a
    // map from roots: a node and a tree search a variable, on 137,000 variables).
    std::vector<int> pieceOfRoot(n, -1), pieceOf(n), localColumn(n);
    std::vector<size_t> columns, rows;
    for (size_t j = 0; j < n; ++j) {
      int& piece = pieceOfRoot[byRows.find(j)];
      if (piece < 0)
        piece = static_cast<int>(columns.size()), columns.push_back(0), rows.push_back(0);
      pieceOf[j] = piece;
      localColumn[j] = static_cast<int>(columns[static_cast<size_t>(piece)]++);
    }
    for (const ProblemRow& row : p_.rows)
      if (!row.terms.empty())
        ++rows[static_cast<size_t>(pieceOf[static_cast<size_t>(row.terms[0].first)])];
    pieces_.resize(columns.size());
    for (size_t i = 0; i < pieces_.size(); ++i) {
      pieces_[i].columns.reserve(columns[i]);
      pieces_[i].problem.variables.reserve(columns[i]);
      pieces_[i].rows.reserve(rows[i]);
      pieces_[i].problem.rows.reserve(rows[i]);
    }
    for (size_t j = 0; j < n; ++j) {
      Piece& piece = pieces_[static_cast<size_t>(pieceOf[j])];
      piece.columns.push_back(static_cast<int>(j));
      piece.problem.variables.push_back(p_.variables[j]);
    }
    for (size_t r = 0; r < p_.rows.size(); ++r) {
      const ProblemRow& row = p_.rows[r];
      size_t index;
      if (row.terms.empty()) {
        index = pieces_.size();
        pieces_.emplace_back();
      } else {
        index = static_cast<size_t>(pieceOf[static_cast<size_t>(row.terms.front().first)]);
      }
      Piece& piece = pieces_[index];
      ProblemRow& local = piece.problem.rows.emplace_back();
      local.terms.reserve(row.terms.size());
      for (const auto& [j, a] : row.terms)
        local.terms.push_back({localColumn[static_cast<size_t>(j)], a});
      local.sense = row.sense, local.rhs = row.rhs, local.name = row.name;
      piece.rows.push_back(static_cast<int>(r));
    }
  }

  void add(const PresolveSizes& s) {
    PresolveReport& r = result_.presolve;
    r.variables += s.variables, r.rows += s.rows, r.classes += s.classes, r.rowsLeft += s.rowsLeft;
    r.merged += s.merged, r.fixed += s.fixed, r.slacks += s.slacks,
        r.rowsToBounds += s.singletonRows;
    r.duplicateRows += s.duplicateRows, r.satisfiedRows += s.satisfiedRows, r.capped += s.capped;
  }

  /// A piece whose presolve ran out of time: one part without a point, named in the answer.
  void unpresolved(size_t index) {
    const Piece& piece = pieces_[index];
    Part part;
    part.piece = index;
    part.columns = piece.columns;
    part.unsolvable = true;
    part.report.variables = static_cast<int>(piece.columns.size());
    part.report.rows = static_cast<int>(piece.rows.size());
    part.report.name = columnsName(p_, part.columns);
    part.report.status = SolveStatus::NoSolutionInTime;
    part.report.method = "not presolved in time";
    parts_.push_back(std::move(part));
  }

  /// The piece's presolved problem, cut into components by its rows.
  void split(size_t index) {
    const Piece& piece = pieces_[index];
    const SearchProblem& sp = piece.pre.problem;
    for (RowComponent& component : rowComponents(sp)) {
      Part& part = parts_.emplace_back();
      part.piece = index;
      part.vars = std::move(component.vars);
      part.rows = std::move(component.rows);
      part.local = std::move(component.problem);
      for (int k : part.vars)
        for (int col : piece.pre.varColumns[static_cast<size_t>(k)])
          part.columns.push_back(piece.columns[static_cast<size_t>(col)]);
      std::vector<int> problemRows;
      for (size_t i = 0; i < part.rows.size(); ++i) {
        part.size += part.local.rows[i].terms.size();
        for (int origin : piece.pre.rowOrigins[static_cast<size_t>(part.rows[i])])
          problemRows.push_back(piece.rows[static_cast<size_t>(origin)]);
      }
      part.size += part.vars.size();
      std::sort(part.columns.begin(), part.columns.end());
      std::sort(problemRows.begin(), problemRows.end());
      problemRows.erase(std::unique(problemRows.begin(), problemRows.end()), problemRows.end());
      part.report.classes = static_cast<int>(part.local.vars.size());
      part.report.rowsLeft = static_cast<int>(part.local.rows.size());
      part.report.variables = static_cast<int>(part.columns.size());
      part.report.rows = static_cast<int>(problemRows.size());
      part.report.name = columnsName(p_, part.columns);
      if (o_.cache) part.key = componentKey(part.local);
    }
  }

  void solveParts() {
    result_.components = static_cast<int>(parts_.size());
    std::vector<size_t> order;
    for (size_t i = 0; i < parts_.size(); ++i) {
      Part& part = parts_[i];
      if (part.unsolvable) continue;
      if (o_.cache)
        if (auto x = o_.cache->find(part.key); x && x->size() == part.local.vars.size()) {
          part.outcome = {SolveStatus::Optimal, std::move(*x), 1, "reused", false};
          part.report.reused = true;
          part.done = true;
          ++result_.componentsReused;
          continue;
        }
      order.push_back(i);
      remaining_ += part.size;
      work_ += part.size;
    }
    const bool stopEarly = !o_.cache && std::any_of(pieces_.begin(), pieces_.end(),
                                                    [](const Piece& p) { return p.infeasible; });
    if (stopEarly) return;
    // Small parts first: they finish in microseconds and leave their share to the large ones.
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return parts_[a].size < parts_[b].size; });
    std::atomic<size_t> next{0};
    auto worker = [&] {
      for (size_t i; (i = next++) < order.size();) solvePart(parts_[order[i]]);
    };
    const size_t helpers =
        work_ < kParallelWork
            ? 1
            : std::min<size_t>(static_cast<size_t>(std::max(1, o_.threads)), order.size());
    std::vector<std::future<void>> threads;
    for (size_t t = 1; t < helpers; ++t) threads.push_back(std::async(std::launch::async, worker));
    worker();
    for (auto& t : threads) t.get();
  }

  void solvePart(Part& part) {
    const auto began = SolveClock::now();
    SearchLimits limits;
    limits.interrupt = o_.interrupt;
    {
      // A share of the time left by size; a part's unused share passes on to the later ones.
      const std::lock_guard lock(mutex_);
      const double share =
          remaining_ ? static_cast<double>(part.size) / static_cast<double>(remaining_) : 1;
      remaining_ -= part.size;
      limits.deadline =
          began + std::chrono::duration_cast<SolveClock::duration>((deadline_ - began) * share);
      if (infeasibleSeen_ && !o_.cache) {
        part.report.method = "not solved: another part is infeasible";
        part.report.status = SolveStatus::Infeasible;
        return;
      }
    }
    ComponentOptions options;
    options.parityJoin = o_.parityJoin;
    part.outcome = solveComponent(part.local, limits, options);
    part.done = true;
    part.report.seconds = std::chrono::duration<double>(SolveClock::now() - began).count();
    if (part.outcome.status == SolveStatus::Infeasible) {
      const std::lock_guard lock(mutex_);
      infeasibleSeen_ = true;
    }
    if (o_.cache && part.outcome.status == SolveStatus::Optimal)
      o_.cache->store(part.key, part.outcome.x);
  }

  void assemble() {
    std::vector<std::vector<long>> classValues(pieces_.size());
    for (size_t i = 0; i < pieces_.size(); ++i)
      classValues[i].assign(pieces_[i].pre.problem.vars.size(), 0);
    bool anyLate = false, anyFeasible = false;
    std::vector<const Part*> late;
    for (const Part& part : parts_) {
      ComponentReport report = part.report;
      if (part.done) {
        report.status = part.outcome.status;
        report.method = part.report.reused ? "reused" : part.outcome.method;
        report.provedLowerBound = part.outcome.provedLowerBound;
        result_.componentsJoined += part.outcome.joined;
      }
      if (!part.done && report.method.empty()) {
        report.status = SolveStatus::Infeasible;
        report.method = "not solved: another part is infeasible";
      }
      switch (report.status) {
        case SolveStatus::Optimal:
        case SolveStatus::Feasible:
          anyFeasible = anyFeasible || report.status == SolveStatus::Feasible;
          for (size_t i = 0; i < part.vars.size(); ++i)
            classValues[part.piece][static_cast<size_t>(part.vars[i])] = part.outcome.x[i];
          report.maxF = 1;
          for (size_t i = 0; i < part.local.vars.size(); ++i)
            report.maxF = std::max(report.maxF, maxRatio(part.local.vars[i], part.outcome.x[i]));
          // An optimum's largest ratio is the least any point of its part can have, and the
          // whole problem's largest ratio is at least each part's.
          if (report.status == SolveStatus::Optimal)
            report.provedLowerBound = std::max(report.provedLowerBound, report.maxF);
          break;
        case SolveStatus::Infeasible:
          if (part.done) pieces_[part.piece].infeasible = true;
          break;
        default:
          anyLate = true;
          late.push_back(&part);
          break;
      }
      result_.provedLowerBound = std::max(result_.provedLowerBound, report.provedLowerBound);
      result_.componentReports.push_back(std::move(report));
    }
    result_.interrupted = o_.interrupt && o_.interrupt->load();
    bool anyInfeasible = false;
    for (Piece& piece : pieces_)
      if (piece.infeasible) {
        anyInfeasible = true;
        explain(piece);
        if (!o_.cache) break;
      }
    if (anyInfeasible) {
      result_.status = SolveStatus::Infeasible;
      return;
    }
    if (anyLate) {
      result_.status = SolveStatus::NoSolutionInTime;
      for (const Part* part : late)
        result_.explanation += "no point found in time for the part of " + part->report.name +
                               ", " + std::to_string(part->report.rows) + " rows\n";
      return;
    }
    std::vector<long> x(p_.variables.size(), 0);
    for (size_t i = 0; i < pieces_.size(); ++i) {
      const Piece& piece = pieces_[i];
      // A column presolve fixed has its ratio in every point: a floor on the largest.
      for (size_t c = 0; c < piece.pre.columns.size(); ++c)
        if (const ColumnSource& s = piece.pre.columns[c]; s.kind == ColumnSource::Kind::Fixed)
          if (const auto& goal = piece.problem.variables[c].goal)
            result_.provedLowerBound =
                std::max(result_.provedLowerBound, goalRatio(*goal, s.value));
      const std::vector<long> local = columnValues(piece.problem, piece.pre, classValues[i]);
      for (size_t c = 0; c < local.size(); ++c) x[static_cast<size_t>(piece.columns[c])] = local[c];
    }
    const Violations v = checkSolution(p_, x);
    if (!v.none()) {
      // Never returned as an answer: the check is the last word.
      result_.status = SolveStatus::Error;
      result_.explanation =
          "internal check failed: the answer breaks " + std::to_string(v.rows.size()) +
          " rows and " + std::to_string(v.variables.size()) + " bounds" +
          (v.rows.empty() ? "" : ", first " + p_.rows[static_cast<size_t>(v.rows[0])].name) + "\n";
      return;
    }
    result_.x = std::move(x);
    result_.status = anyFeasible ? SolveStatus::Feasible : SolveStatus::Optimal;
  }

  /// An irreducible conflict of an infeasible piece, in the problem's numbering.
  void explain(const Piece& piece) {
    SearchLimits limits;
    limits.deadline = deadline_;
    limits.interrupt = o_.interrupt;
    std::vector<int> columns(piece.columns.size()), rows(piece.rows.size());
    std::iota(columns.begin(), columns.end(), 0);
    std::iota(rows.begin(), rows.end(), 0);
    const Conflict c = explainInfeasibility(piece.problem, columns, rows, limits);
    for (int r : c.rows) result_.conflictRows.push_back(piece.rows[static_cast<size_t>(r)]);
    for (int j : c.variables)
      result_.conflictVariables.push_back(piece.columns[static_cast<size_t>(j)]);
  }

  SolveResult finish() {
    if (result_.status == SolveStatus::Infeasible) {
      std::sort(result_.conflictRows.begin(), result_.conflictRows.end());
      result_.conflictRows.erase(
          std::unique(result_.conflictRows.begin(), result_.conflictRows.end()),
          result_.conflictRows.end());
      std::sort(result_.conflictVariables.begin(), result_.conflictVariables.end());
      result_.conflictVariables.erase(
          std::unique(result_.conflictVariables.begin(), result_.conflictVariables.end()),
          result_.conflictVariables.end());
      for (int r : result_.conflictRows)
        result_.explanation += p_.rows[static_cast<size_t>(r)].name + "\n";
      for (int j : result_.conflictVariables) {
        const ProblemVariable& v = p_.variables[static_cast<size_t>(j)];
        result_.explanation += v.name + " bounds [" + (v.lo ? std::to_string(*v.lo) : "-inf") +
                               ", " + (v.hi ? std::to_string(*v.hi) : "inf") + "]\n";
      }
    }
    if (!result_.x.empty()) result_.ratios = ratioVector(p_, result_.x);
    result_.seconds = std::chrono::duration<double>(SolveClock::now() - start_).count();
    return std::move(result_);
  }

  const Problem& p_;
  const SolveOptions& o_;
  SolveClock::time_point start_, deadline_;
  SolveResult result_;
  std::vector<Piece> pieces_;
  std::vector<Part> parts_;
  std::mutex mutex_;
  size_t remaining_ = 0, work_ = 0;
  bool infeasibleSeen_ = false;
};

}  // namespace

SolveResult solveProblem(const Problem& problem, const SolveOptions& options) {
  const auto began = SolveClock::now();
  SolveResult result;
  {
    Solver solver(problem, options);
    result = solver.run();
  }
  traceStep("teardown", began);
  return result;
}

}  // namespace iastudio
