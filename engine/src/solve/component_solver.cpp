#include "solve/component_solver.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <optional>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "solve/counted_levels.h"
#include "solve/equality_elimination.h"
#include "solve/feasibility_dive.h"
#include "solve/feasibility_jump.h"
#include "solve/goal_ratios.h"
#include "solve/least_squares_hints.h"
#include "solve/level_bound.h"
#include "solve/level_search.h"
#include "solve/lexicographic_search.h"
#include "solve/lp_feasibility.h"
#include "solve/neighbourhood_search.h"
#include "solve/parity_join.h"
#include "solve/parity_lift_dive.h"
#include "solve/relaxation_dive.h"
#include "solve/relaxation_point.h"
#include "solve/solver_trace.h"

namespace iastudio {

namespace {

/// IASTUDIO_SOLVER_TRACE=1 prints each step of each component with its time (solver_trace.h).
class Trace {
 public:
  explicit Trace(const SearchProblem& p) : on_(solverTraceLevel() >= 1) {
    if (on_)
      std::fprintf(stderr, "component: %zu variables, %zu rows\n", p.vars.size(), p.rows.size());
  }
  void step(const char* what, double largest = 0) {
    if (!on_) return;
    const auto now = SolveClock::now();
    std::fprintf(stderr, "  %-34s %9.4f s  largest ratio %g\n", what,
                 std::chrono::duration<double>(now - last_).count(), largest);
    last_ = now;
  }

 private:
  bool on_;
  SolveClock::time_point last_ = SolveClock::now();
};

// Components up to this many variables go to the exact search when no dive found a point.
constexpr size_t kExactVariables = 60;
constexpr long kExactNodes = 200'000;
// Before the neighbourhood search, components up to this size try the exact search from the
// bisection's point, on a small budget: from a good point it often proves the optimum at once
// (96 variables: 4 ms, against 73 ms of neighbourhoods), and when it does not it stops early.
constexpr size_t kEarlyProofVariables = 150;
// Counted levels (counted_levels.h) where the level method stops: a question per level and
// count, each on the part with an indicator per entry and kept level, so small parts only
// (Top.brep's 256-variable part needs it: IIA's vector was better from rank 9), on a budget by
// size: where its questions stay undecided the neighbourhoods after it do better with the
// time, and a goal edit re-solves such a part each time.
constexpr size_t kCountedLevelVariables = 400;
constexpr double kCountedSeconds = 0.1, kCountedSecondsPerVariable = 0.004;
constexpr long kEarlyProofNodes = 5000;
// After the neighbourhood search, components up to this size get the exact search again: from
// the improved point a proof is cheap (268 variables: 18 ms) where it was not from the first.
constexpr size_t kProofVariables = 300;
constexpr long kProofNodes = 20000;
// Parts up to this size settle their ratio vector level by level after the bisection
// (level_search.h), before any neighbourhood; not the paved parts the T-join started, whose
// neighbourhoods reach the same vectors 2-9x sooner (perturbed pave1 AA-CC: 0.15-0.36 s
// against 0.95-3.4 s).
constexpr size_t kLevelSearchVariables = 10000;
// After the level method went through every level without proof, the neighbourhoods get as
// long as it took, and at least this long.
constexpr std::chrono::milliseconds kNeighbourhoodsAfterLevels{50};
// Of those, how many times at most the neighbourhood search stops for a proof when it stalls.
constexpr int kStallProofs = 4;
// The dive's budget of nodes, per variable.
constexpr long kDiveNodesPerVariable = 1;
// A first dive's time: fixed, plus per variable.
constexpr double kDiveSeconds = 0.25;
constexpr double kDiveSecondsPerVariable = 2.5e-4;
// Parts with parity rows this large try the parity lift before the dive from the goals.
constexpr size_t kLiftFirstVariables = 100;
// The first dive's budget of nodes per variable on a part with parity rows.
constexpr long kParityDiveNodesPerVariable = 2;
// lp_solve runs on parts up to this size only: beyond it, building its model and its first
// factorisation take seconds before it first looks at the time (10.8 s past a 1.3 s share on
// 46,897 variables), and its relaxation alone takes 20 s on 6,821 (bench/results-solver.md).
constexpr size_t kLpVariables = 5000;
// Parts this large and up to kRelaxationVariables round a relaxation point (relaxation_point.h)
// where a capped dive fails; beyond it the factorisation costs seconds (46,897 variables: 2.5 s,
// 54,831: 4.2 s) and the point near the relaxation was not found even in 60 s (assembly-800x16
// and free-800x16). A first point comes from it on parts beyond lp_solve's reach.
constexpr size_t kRelaxationFrom = 1000;
constexpr size_t kRelaxationVariables = 25000;
// Nor where a long row makes the factorisation dense: C^T C at most this many entries before
// fill (assembly-250x8's part: 0.2 million; a cap of 3,000 holes paved: 81 million).
constexpr size_t kRelaxationEntries = 2'000'000;
// The first local search: at most this many steps per variable (6,821 variables needed 2,900).
constexpr long kJumpStepsPerVariable = 200;
// A repair under a cap by the local search: at most this many steps per variable.
constexpr long kRepairStepsPerVariable = 20;
// The local search from the relaxation's rounded point: at most this many steps per variable
// (the points it found took 71-168 steps on parts of 13,056-17,800 variables).
constexpr long kRelaxationJumpStepsPerVariable = 2;
constexpr long kRelaxationJumpSteps = 2000;
// Bisection steps on the largest ratio by capped dives (the last tries just under the best).
constexpr int kCapSteps = 14;

std::vector<long> idealPoint(const SearchProblem& p) {
  std::vector<long> x;
  for (const SearchVariable& v : p.vars) x.push_back(bestValue(v, v.lo, v.hi, v.parity));
  return x;
}

double largestRatio(const SearchProblem& p, const std::vector<long>& x) {
  double f = 1;
  for (size_t k = 0; k < p.vars.size(); ++k) f = std::max(f, maxRatio(p.vars[k], x[k]));
  return f;
}

ComponentOutcome optimal(const SearchProblem& p, std::vector<long> x, std::string method) {
  ComponentOutcome out;
  out.status = SolveStatus::Optimal;
  out.provedLowerBound = largestRatio(p, x);
  out.x = std::move(x);
  out.method = std::move(method);
  return out;
}

/// The same limits with a deadline 1 / parts of the time left away.
SearchLimits shareOfTimeLeft(const SearchLimits& limits, int parts) {
  SearchLimits out = limits;
  const auto now = SolveClock::now();
  if (limits.deadline > now) out.deadline = now + (limits.deadline - now) / parts;
  return out;
}

ComponentOutcome noTimeLeft() {
  ComponentOutcome out;
  out.status = SolveStatus::NoSolutionInTime;
  out.method = "no time left";
  return out;
}

ComponentOutcome infeasible(std::string method) {
  ComponentOutcome out;
  out.status = SolveStatus::Infeasible;
  out.method = std::move(method);
  return out;
}

}  // namespace

ComponentOutcome solveComponent(const SearchProblem& p, const SearchLimits& limits,
                                const ComponentOptions& options) {
  // A small part dives and runs its exact search even past its share of the time (each looks
  // at the clock only every few hundred nodes): its proof costs microseconds, and a part solved
  // first among large ones must not be left unproved because its share was that small.
  const bool small = p.vars.size() <= kExactVariables;
  // A large part whose share is gone is not begun: even its ideal point is tens of milliseconds
  // on 50,000 classes of many goals.
  if (!small && limits.stop()) return noTimeLeft();
  std::vector<long> ideal = idealPoint(p);
  if (p.rows.empty()) return optimal(p, std::move(ideal), "each variable alone");
  if (satisfies(p, ideal)) return optimal(p, std::move(ideal), "ideal point");

  std::optional<std::vector<long>> point;
  std::string method;
  Trace trace(p);
  const bool paved = options.parityJoin && parityJoinApplies(p);
  if (paved) {
    ParityJoinResult joined = solveParityJoin(p, limits);
    trace.step("parity join", joined.x.empty() ? 0 : largestRatio(p, joined.x));
    if (joined.status == ParityJoinStatus::Optimal) {
      ComponentOutcome out = optimal(p, std::move(joined.x), "parity join");
      out.joined = true;
      return out;
    }
    if (joined.status == ParityJoinStatus::Infeasible) {
      ComponentOutcome out = infeasible("parity join");
      out.joined = true;
      return out;
    }
    if (joined.status == ParityJoinStatus::Stopped)
      point = std::move(joined.x), method = "parity join";
  }
  if (!point && !small && limits.stop()) return noTimeLeft();  // the join took its share
  // A first point. Dives first, each variable starting at its best value (a parity row's
  // helper at the value its row then asks): uncapped, then with every ratio capped (finite
  // domains let propagation bound each row from both sides). Where dives thrash, lp_solve's
  // continuous relaxation, rounded, is a better place to start them from (mapped rows are near
  // totally unimodular). An exhausted uncapped dive is a proof of infeasibility.
  const auto eliminationStarted = SolveClock::now();
  const Eliminated reduced = eliminateEqualities(p);
  const SolveClock::duration eliminationTime = SolveClock::now() - eliminationStarted;
  if (reduced.infeasible) return infeasible("elimination");
  trace.step("elimination");
  const LevelBound floor = provedLevelBound(p, INFINITY, limits);
  trace.step("propagated bound");
  // Every equality eliminated, long ones too (a local search cannot keep an equality); made once,
  // when first needed.
  std::optional<Eliminated> forJump;
  auto jumpSystem = [&]() -> const Eliminated& {
    if (!forJump) forJump = eliminateEqualities(p, false, kJumpPivotRow);
    return *forJump;
  };
  SearchLimits dive = limits;
  dive.nodes = kDiveNodesPerVariable * static_cast<long>(p.vars.size()) + 1000;
  const std::vector<long> idealHints = extendPoint(p, ideal);
  auto tryDive = [&](double cap, const std::vector<long>& hints, const char* how,
                     bool allTimeLeft = false, long nodes = 0) {
    if (point || (limits.stop() && !small)) return false;
    // Each try gets a fifth of the time left, and no more than its size warrants (a dive that
    // succeeds takes well under a millisecond per variable), so a thrashing dive leaves room
    // for the next.
    SearchLimits attempt = dive;
    const auto warranted = std::chrono::duration_cast<SolveClock::duration>(
        std::chrono::duration<double>(kDiveSeconds + kDiveSecondsPerVariable * p.vars.size()));
    attempt.deadline =
        allTimeLeft ? limits.deadline
                    : std::min({limits.deadline,
                                SolveClock::now() + (limits.deadline - SolveClock::now()) / 5,
                                SolveClock::now() + warranted});
    // The last resort has no node budget: only the time bounds it.
    if (allTimeLeft) attempt.nodes = std::numeric_limits<long>::max();
    if (nodes > 0) attempt.nodes = nodes;  // a budget of its own (0: the dive's)
    const SearchResult r = feasibilityDive(reduced, cap, attempt, &hints);
    if (r.best) point = r.best, method = how;
    return std::isinf(cap) && r.status == SearchStatus::Infeasible;
  };
  // Where parity rows make dives thrash: the points of one residue mod 2, a parity-free problem.
  const bool hasParity =
      std::any_of(p.rows.begin(), p.rows.end(), [](const SearchRow& r) { return r.even; });
  std::unique_ptr<ParityLiftDive> lifter;  // made when first needed
  auto lift = [&]() -> ParityLiftDive& {
    if (!lifter) lifter = std::make_unique<ParityLiftDive>(p);
    return *lifter;
  };
  // Making the lift is two more eliminations of the part, which do not look at the clock: not
  // begun with less time left than that (assembly-500x10 at --time-limit 0.2: 0.07 s past it).
  auto liftFits = [&]() {
    return lifter || small || SolveClock::now() + 2 * eliminationTime <= limits.deadline;
  };
  auto liftedDive = [&](double cap, const std::vector<long>& reference,
                        const std::vector<double>* relaxedPoint, const SearchLimits& attempt) {
    if (!liftFits()) return ParityLiftDive::Outcome{};
    return lift().dive(cap, reference, relaxedPoint, attempt, kDiveNodesPerVariable);
  };
  // The relaxation, made when first needed and where its factorisation fits the time left.
  std::unique_ptr<RelaxationPoint> relaxation;
  bool relaxationTried = false;
  auto relaxed = [&]() -> RelaxationPoint* {
    if (!relaxationTried && p.vars.size() >= kRelaxationFrom &&
        p.vars.size() <= kRelaxationVariables) {
      relaxationTried = true;
      const double left =
          std::chrono::duration<double>(limits.deadline - SolveClock::now()).count();
      if (RelaxationPoint::worthFactorising(p.vars.size(), left) &&
          RelaxationPoint::productEntries(p) <= kRelaxationEntries) {
        relaxation = std::make_unique<RelaxationPoint>(p);
        if (!relaxation->ready()) relaxation.reset();
      }
      trace.step("relaxation factorised");
    }
    return relaxation.get();
  };
  // Integer points in a box around the relaxation's point under the cap.
  auto nearRelaxation = [&](double cap,
                            const SearchLimits& attempt) -> std::optional<std::vector<long>> {
    RelaxationPoint* r = relaxed();
    if (!r) return std::nullopt;
    const SolveClock::duration given = attempt.deadline - SolveClock::now();
    const std::vector<double> x = r->solve(cap, attempt);
    if (x.empty()) return std::nullopt;
    std::vector<long> rounded(x.size(), 0);  // a value far out (or not a number): 0
    for (size_t k = 0; k < x.size(); ++k)
      if (std::abs(x[k]) < 1e15) rounded[k] = std::lround(x[k]);
    std::optional<std::vector<long>> found;
    if (hasParity) {
      // The relaxation drops parities: its rounded point breaks paved faces by the thousand,
      // and the dives near it thrash (assembly-free-500x10's 21,269 classes: no point in 20 s).
      ParityLiftDive::Outcome lifted = liftedDive(cap, rounded, &x, attempt);
      found = std::move(lifted.x);
    }
    if (!found) found = relaxationDive(p, x, cap, attempt);
    if (found && !satisfies(p, *found)) found.reset();
    if (found || limits.stop()) return found;
    // Where the dives fail the rounded point is often nearly a point of the rows without their
    // parities: local search makes it one, and with parity rows the lift from there keeps it (a
    // mapped assembly of 500 blocks with holes: a point 0.4 s into it, where the dives found
    // none in 11 s). After the dives, whose points are better where they find one (the first on
    // assembly-free-500x10: 4.2 against 6.4), on a budget of steps and as long again as they had.
    SearchLimits more = limits;
    more.deadline = std::min(limits.deadline, SolveClock::now() + std::max(given, {}));
    more.nodes =
        kRelaxationJumpSteps + kRelaxationJumpStepsPerVariable * static_cast<long>(p.vars.size());
    if (hasParity) {
      if (liftFits()) found = lift().jump(cap, rounded, more).x;
    } else {
      found = feasibilityJump(jumpSystem(), extendPoint(p, rounded), cap, more).point;
    }
    if (found && !satisfies(p, *found)) found.reset();
    return found;
  };
  const bool lpFits = p.vars.size() <= kLpVariables;
  // Beyond lp_solve's reach the relaxation is the surer way to a first point: there the dive
  // from the goals thrashes (assembly-250x8's 6,821 variables: 2 s without a point).
  // Not where the T-join's stopped search left a point already (a paved part of 5,046 classes:
  // its point of max f 5 was replaced, the bisection took 2.3 s to get back to 5 and the vector
  // ended worse from rank 5).
  auto tryNearRelaxation = [&]() {
    if (point || limits.stop()) return;
    if ((point = nearRelaxation(INFINITY, shareOfTimeLeft(limits, 4))))
      method = "near the relaxation";
    trace.step("near the relaxation", point ? largestRatio(p, *point) : 0);
  };
  if (!lpFits) tryNearRelaxation();
  // On a larger part with parity rows the dive from the goals mostly thrashes where the parity
  // lift finds a point in milliseconds (assembly-30x3's part of 268 classes: a dive of 1,268
  // nodes took 79 ms without a point, the lift 1.8 ms): the lift first there. On smaller parts
  // the lift's set-up costs more than a dive that succeeds (the mixed set's assemblies of 75 to
  // 346 variables, lift first everywhere: 12-22 % slower).
  const bool liftFirst = hasParity && p.vars.size() >= kLiftFirstVariables;
  auto tryLift = [&](const char* step) {
    if (point || (limits.stop() && !small)) return false;
    const ParityLiftDive::Outcome lifted =
        liftedDive(INFINITY, ideal, nullptr, shareOfTimeLeft(limits, 5));
    if (lifted.x) point = lifted.x, method = "dive on the parity lift";
    trace.step(step, point ? largestRatio(p, *point) : 0);
    return lifted.refuted;
  };
  if (liftFirst && tryLift("parity lift")) return infeasible("parity lift");
  // Within lp_solve's reach too, where the lift found none: the relaxation's neighbourhood
  // before a dive from the goals (assembly-120x6-2030's 2,372 classes: a point in 0.06 s where
  // the dive, lp_solve's relaxation and the dive from it failed and the local search took
  // 4.5 s; optimal in 1.1 s, before 8.6 s).
  if (lpFits && liftFirst) tryNearRelaxation();
  // With parity rows the dive from the goals succeeds in under a node per variable or thrashes
  // (a random part of 23 classes: 1,023 nodes and 10 ms without a point, where the lift then
  // took 0.2 ms): a short first dive there.
  const long firstNodes =
      hasParity ? kParityDiveNodesPerVariable * static_cast<long>(p.vars.size()) + 50 : 0;
  if (tryDive(INFINITY, idealHints, "dive", false, firstNodes))
    return infeasible("feasibility dive");
  trace.step("dive", point ? largestRatio(p, *point) : 0);
  if (hasParity && !liftFirst && tryLift("parity lift")) return infeasible("parity lift");
  if (!point && !limits.stop() && lpFits) {
    // lp_solve on a large part can take most of the time (15.8 s of 20 on 6,821 variables):
    // a quarter of what is left, so the dives after it keep the rest.
    const LpRelaxation lp = lpRelaxation(p, shareOfTimeLeft(limits, 4));
    trace.step("LP relaxation");
    if (lp.infeasible) return infeasible("LP relaxation");
    if (!lp.hints.empty())
      tryDive(INFINITY, extendPoint(p, lp.hints), "dive from the LP relaxation");
    trace.step("dive from the LP", point ? largestRatio(p, *point) : 0);
  }
  // Where the local search starts: the goals, or the least-squares point where it was made.
  std::vector<long> leastSquares;
  if (!point && !limits.stop() && !lpFits) {
    const std::vector<long> ls = leastSquaresHints(p, limits);
    trace.step("least-squares hints");
    if (!ls.empty()) {
      leastSquares = extendPoint(p, ls);
      tryDive(INFINITY, leastSquares, "dive from the least-squares point");
      trace.step("dive from least squares", point ? largestRatio(p, *point) : 0);
    }
  }
  if (!point && !limits.stop()) {
    // The dive thrashed (and lp_solve, where it runs, neither refuted nor led to a point): local
    // search over whole points, then a dive from where it got to. Steps are budgeted by size as
    // well, so a part with no point does not spend a quarter of the time here.
    SearchLimits jumpLimits = shareOfTimeLeft(limits, 4);
    jumpLimits.nodes = kJumpStepsPerVariable * static_cast<long>(p.vars.size()) + 20000;
    const JumpResult jump = feasibilityJump(
        jumpSystem(), leastSquares.empty() ? idealHints : leastSquares, INFINITY, jumpLimits);
    if (jump.point && satisfies(p, *jump.point)) point = jump.point, method = "feasibility jump";
    trace.step("feasibility jump", point ? largestRatio(p, *point) : 0);
    if (!point && !jump.hints.empty())
      tryDive(INFINITY, jump.hints, "dive from the feasibility jump");
    trace.step("dive from the jump", point ? largestRatio(p, *point) : 0);
  }
  tryDive(std::max(8.0, 8 * floor.value), idealHints, "capped dive");
  trace.step("capped dive", point ? largestRatio(p, *point) : 0);
  if (p.vars.size() <= kExactVariables && !point) {
    SearchLimits exact = limits;
    exact.nodes = kExactNodes;
    const SearchResult r = lexicographicSearch(p, exact);
    if (r.status == SearchStatus::Optimal) return optimal(p, *r.best, "exact search");
    if (r.status == SearchStatus::Infeasible) return infeasible("exact search");
    if (r.best) point = r.best, method = "exact search (stopped)";
    trace.step("exact search (stopped)", point ? largestRatio(p, *point) : 0);
  }
  if (!point && !limits.stop() && lpFits) {
    LpPoint lp = lpSolvePoint(p, shareOfTimeLeft(limits, 4));
    if (lp.provedInfeasible) return infeasible("lp_solve");
    if (lp.x) point = std::move(lp.x), method = "lp_solve";
  }
  trace.step("lp_solve", point ? largestRatio(p, *point) : 0);
  if (!point && !limits.stop() && tryDive(INFINITY, idealHints, "long dive", true))
    return infeasible("feasibility dive");
  trace.step("long dive", point ? largestRatio(p, *point) : 0);
  ComponentOutcome out;
  if (!point) {
    out.status = SolveStatus::NoSolutionInTime;
    out.method = method.empty() ? "no point found" : method;
    return out;
  }
  // The first level by bisection: capped dives find points under a cap, propagation (and dives
  // that exhaust their tree) refute caps.
  double largest = largestRatio(p, *point);
  LevelBound bound = provedLevelBound(p, largest, limits);
  if (!bound.firstLevelProved) {
    // Each dive starts from the best point so far and gets a tenth of the time left; two dives
    // in a row that neither find a point nor refute the cap end the bisection, leaving the
    // rest of the time to the neighbourhood search.
    double lo = bound.value, hi = largest;
    int unsettled = 0;
    for (int i = 0; i < kCapSteps && hi > lo * (1 + 1e-3) && unsettled < 2 && !limits.stop(); ++i) {
      const double cap = i + 1 == kCapSteps ? hi * (1 - 1e-9) : std::sqrt(lo * hi);
      SearchLimits attempt = dive;
      attempt.deadline =
          std::min(limits.deadline, SolveClock::now() + (limits.deadline - SolveClock::now()) / 10);
      const std::vector<long> hints = extendPoint(p, *point);
      SearchResult r = feasibilityDive(reduced, cap, attempt, &hints);
      if (!r.best && r.status != SearchStatus::Infeasible && !limits.stop()) {
        SearchLimits near = limits;
        near.deadline = std::min(limits.deadline,
                                 SolveClock::now() + (limits.deadline - SolveClock::now()) / 10);
        r.best = nearRelaxation(cap, near);
      }
      if (!r.best && r.status != SearchStatus::Infeasible && !limits.stop()) {
        // The dive neither found nor refuted: repair the best point under the cap instead.
        SearchLimits repair = attempt;
        repair.deadline = std::min(limits.deadline,
                                   SolveClock::now() + (limits.deadline - SolveClock::now()) / 10);
        // A step budget by size too: under a cap with no point the search would use all its time.
        repair.nodes = kRepairStepsPerVariable * static_cast<long>(p.vars.size()) + 2000;
        const JumpResult jump = feasibilityJump(jumpSystem(), hints, cap, repair);
        if (jump.point && satisfies(p, *jump.point)) r.best = jump.point;
      }
      if (r.best) {
        point = r.best;
        hi = largestRatio(p, *point);
        method = method.empty() ? "capped dives" : method + " + capped dives";
        unsettled = 0;
      } else {
        if (r.status == SearchStatus::Infeasible) bound.value = std::max(bound.value, cap);
        unsettled = r.status == SearchStatus::Infeasible ? 0 : unsettled + 1;
        lo = cap;
      }
    }
    largest = largestRatio(p, *point);
    if (bound.value >= largest * (1 - 1e-9)) bound.firstLevelProved = true, bound.value = largest;
  }
  trace.step("capped-dive bisection", largest);
  LevelSearchState levelsStopped;
  bool levelsRan = false;
  SolveClock::duration levelSeconds{};
  if (p.vars.size() <= kLevelSearchVariables && !paved && (small || !limits.stop())) {
    levelsRan = true;
    LevelSearchLimits levels;
    levels.limits = limits;
    levels.lpVariables = kLpVariables;
    levels.relaxation = RelaxationPoint::productEntries(p) <= kRelaxationEntries;
    const auto started = SolveClock::now();
    const SearchResult r = levelSearch(p, *point, levels, &levelsStopped);
    levelSeconds = SolveClock::now() - started;
    if (r.best) point = r.best;
    trace.step("level search", largestRatio(p, *point));
    if (r.status == SearchStatus::Optimal)
      return optimal(p, std::move(*point), method + " + level search");
  }
  if (p.vars.size() <= kCountedLevelVariables && !paved && (small || !limits.stop())) {
    // Levels the level method could not settle (ties), with each level's count kept as a row.
    CountedLevelLimits levels;
    levels.limits = limits;
    levels.lpVariables = kLpVariables;
    // A budget by size: where its questions stay undecided, the neighbourhoods after it do
    // better with the time (and a goal edit on such a part is re-solved each time).
    levels.limits.deadline =
        std::min(limits.deadline,
                 SolveClock::now() +
                     std::chrono::duration_cast<SolveClock::duration>(std::chrono::duration<double>(
                         kCountedSeconds +
                         kCountedSecondsPerVariable * static_cast<double>(p.vars.size()))));
    const SearchResult r =
        countedLevelSearch(p, *point, levels, levelsRan ? &levelsStopped : nullptr);
    if (r.best) point = r.best;
    trace.step("counted levels", largestRatio(p, *point));
    if (r.status == SearchStatus::Optimal)
      return optimal(p, std::move(*point), method + " + counted levels");
  }
  if (p.vars.size() <= kEarlyProofVariables && (small || !limits.stop())) {
    SearchLimits proof = limits;
    // Small parts keep the exact search's full budget: it is their proof.
    proof.nodes = small ? kExactNodes : kEarlyProofNodes;
    const SearchResult r = lexicographicSearch(p, proof, &*point);
    if (r.best) point = r.best;
    trace.step("exact search from the bisection", largestRatio(p, *point));
    if (r.status == SearchStatus::Optimal)
      return optimal(p, std::move(*point), method + " + exact search");
  }
  // Where the exact proof fits, it also runs whenever the neighbourhoods stall (a few times at
  // most): from a point no neighbourhood improves it is often cheap, and showing that no
  // neighbourhood improves takes far longer (assembly-30x3: 195 neighbourhoods for 8 moves).
  std::optional<std::vector<long>> proved;
  int checks = 0;
  const auto proveAtStall = [&](const std::vector<long>& x) {
    if (checks++ >= kStallProofs || (limits.stop() && !small)) return false;
    SearchLimits proof = limits;
    proof.nodes = kProofNodes;
    SearchResult r = lexicographicSearch(p, proof, &x);
    if (r.status != SearchStatus::Optimal || !r.best) return false;
    proved = std::move(r.best);
    return true;
  };
  // After levels settled one by one to the last (past where their proof ended), neighbourhoods
  // rarely find more: on random parts of 300-800 variables 1.2-4.2 s of them changed nothing
  // or an entry beyond rank 100. They get as long as the levels took.
  SearchLimits neighbourhoods = limits;
  if (levelsStopped.throughEveryLevel)
    neighbourhoods.deadline = std::min(
        limits.deadline, SolveClock::now() + std::max<SolveClock::duration>(
                                                 levelSeconds, kNeighbourhoodsAfterLevels));
  improveByNeighbourhoods(
      p, *point, neighbourhoods,
      p.vars.size() <= kProofVariables ? StallCheck(proveAtStall) : StallCheck());
  trace.step("neighbourhoods", largestRatio(p, proved ? *proved : *point));
  if (proved) return optimal(p, std::move(*proved), method + " + neighbourhoods + exact proof");
  method += " + neighbourhoods";
  if (p.vars.size() <= kProofVariables && (small || !limits.stop())) {
    SearchLimits proof = limits;
    proof.nodes = kProofNodes;
    const SearchResult r = lexicographicSearch(p, proof, &*point);
    if (r.best) point = r.best;
    trace.step("exact proof", largestRatio(p, *point));
    if (r.status == SearchStatus::Optimal)
      return optimal(p, std::move(*point), method + " + exact proof");
  }
  out.status = SolveStatus::Feasible;
  out.provedLowerBound = bound.value;
  out.x = std::move(*point);
  out.method = method + (bound.firstLevelProved ? " (largest ratio proved)" : "");
  return out;
}

}  // namespace iastudio
