// Parity-only components solved as T-joins (engine/src/solve/parity_join.cpp): hand-checked
// fixtures, agreement with brute force and with the general method on 500 seeded random parity
// problems, and Cubit's paved problems against IIA's own solutions.

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <random>

#include "generators/problem_generators.h"
#include "iastudio/problem.h"
#include "iastudio/problem_json.h"
#include "iastudio/solver.h"
#include "solve/parity_join.h"
#include "solve/presolve.h"
#include "support/cubit_benchmarks.h"

using namespace iastudio;

namespace {

ProblemVariable var(long lo, std::optional<long> hi, std::optional<double> goal) {
  ProblemVariable v;
  v.lo = lo, v.hi = hi, v.goal = goal;
  return v;
}

ProblemRow row(std::vector<std::pair<int, long>> terms, Sense sense, long rhs = 0) {
  ProblemRow r;
  r.terms = std::move(terms), r.sense = sense, r.rhs = rhs;
  return r;
}

SolveOptions generalMethodOnly() {
  SolveOptions o;
  o.parityJoin = false;
  return o;
}

/// The optimum by enumeration of the goal variables; each slack (the last variable of its row,
/// coefficient +-2) follows from its row, and sits at its lower bound without one.
std::optional<std::vector<double>> bruteForce(const Problem& p, int goalVariables) {
  std::vector<long> x(p.variables.size(), 0);
  for (size_t j = static_cast<size_t>(goalVariables); j < x.size(); ++j) x[j] = *p.variables[j].lo;
  std::optional<std::vector<double>> best;
  std::function<void(int)> walk = [&](int j) {
    if (j == goalVariables) {
      for (const ProblemRow& r : p.rows) {
        if (r.sense != Sense::Equal) continue;
        long s = 0;
        for (size_t t = 0; t + 1 < r.terms.size(); ++t)
          s += r.terms[t].second * x[static_cast<size_t>(r.terms[t].first)];
        const auto [slack, a] = r.terms.back();
        if ((r.rhs - s) % a != 0) return;
        x[static_cast<size_t>(slack)] = (r.rhs - s) / a;
      }
      if (!checkSolution(p, x).none()) return;
      const auto f = ratioVector(p, x);
      if (!best || compareRatioVectors(f, *best) < 0) best = f;
      return;
    }
    for (long v = *p.variables[static_cast<size_t>(j)].lo;
         v <= *p.variables[static_cast<size_t>(j)].hi; ++v) {
      x[static_cast<size_t>(j)] = v;
      walk(j + 1);
    }
  };
  walk(0);
  return best;
}

}  // namespace

TEST(ParityJoin, TwoSmallMovesBeatOneLargeOne) {
  // Rows A = {d, p} and B = {d, q} are odd at the goals (2 + 3), C = {p, q} is even. Moving d to
  // 3 fixes A and B with one ratio of 1.5 (the smallest sum of ratios, 3.5); moving p and q to 4
  // costs two ratios of 4/3 (sum 3.67) but a smaller worst one: the lexicographic optimum.
  Problem p;
  p.variables = {var(1, std::nullopt, 2.0), var(1, std::nullopt, 3.0), var(1, std::nullopt, 3.0)};
  p.rows = {row({{0, 1}, {1, 1}}, Sense::Even), row({{0, 1}, {2, 1}}, Sense::Even),
            row({{1, 1}, {2, 1}}, Sense::Even)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(r.componentsJoined, 1);
  EXPECT_EQ(r.x, (std::vector<long>{2, 4, 4}));
  const SolveResult general = solveProblem(p, generalMethodOnly());
  EXPECT_EQ(general.componentsJoined, 0);
  EXPECT_EQ(general.x, r.x);
}

TEST(ParityJoin, ABindingMinimumSumIsRestoredByBranching) {
  // Cubit's form -x1 - x2 - x3 - x4 + 2 e = 0 with e >= 3: the sum is even and at least 6. At the
  // goals it is 5; the parity alone would move x4 down to 1 (sum 4, too small). The optimum raises
  // x4 to 3 (ratio 1.875) rather than a goal-1 curve to 2 (ratio 2).
  Problem p;
  p.variables = {var(1, 9, 1.0), var(1, 9, 1.0), var(1, 9, 1.0), var(1, 9, 1.6), var(3, 9, {})};
  p.rows = {row({{0, -1}, {1, -1}, {2, -1}, {3, -1}, {4, 2}}, Sense::Equal)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(r.componentsJoined, 1);
  EXPECT_EQ(r.x, (std::vector<long>{1, 1, 1, 3, 3}));
  EXPECT_EQ(compareRatioVectors(r.ratios, *bruteForce(p, 4)), 0);
}

TEST(ParityJoin, ParityWithoutASolutionIsRefutedAndExplainedWithoutBranchAndBound) {
  // x is even by row 0 and odd by row 1: presolve reads each row as x's parity (its slack made a
  // range) and the two parities contradict, which proves it; the deletion filter's oracle is the
  // same exact machinery (lp_solve would branch until its time limit on such a refutation).
  Problem p;
  p.variables = {var(1, 9, 2.0), var(1, 9, {}), var(1, 9, {})};
  p.rows = {row({{0, -1}, {1, 2}}, Sense::Equal, 0), row({{0, -1}, {2, 2}}, Sense::Equal, 1)};
  p.rows[0].name = "x even", p.rows[1].name = "x odd";
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_EQ(r.explanation, "x even\nx odd\n");
  EXPECT_LT(r.seconds, 1.0);  // not a time limit: a proof
}

TEST(ParityJoin, AgreesWithBruteForceAndTheGeneralMethodOn500RandomParityProblems) {
  std::mt19937 rng(2718);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int feasible = 0, joined = 0, infeasible = 0, rangesBind = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p;
    const int n = uniform(1, 6), rows = uniform(1, 4);
    for (int j = 0; j < n; ++j)
      p.variables.push_back(var(uniform(0, 5) == 0 ? 0 : 1, 5, uniform(1, 16) / 4.0));
    // Each variable in at most two rows (a curve bounds at most two paved surfaces), mostly
    // with Cubit's signs (-1), sometimes +1 or -2 (no effect on the parity).
    std::vector<std::vector<std::pair<int, long>>> terms(static_cast<size_t>(rows));
    for (int j = 0; j < n; ++j) {
      const int first = uniform(-1, rows - 1), second = uniform(-1, rows - 1);
      for (int r : {first, second}) {
        auto& t = terms[static_cast<size_t>(r < 0 ? 0 : r)];
        if (r < 0 || (!t.empty() && t.back().first == j)) continue;
        const int kind = uniform(0, 5);
        t.push_back({j, kind == 0 ? -2 : kind == 1 ? 1 : -1});
      }
    }
    for (auto& t : terms) {
      if (t.empty()) t.push_back({uniform(0, n - 1), -1});
      if (uniform(0, 1)) {  // Cubit's form: s + 2 e = rhs with a goal-less e >= 1, 2 or 3
        t.push_back({static_cast<int>(p.variables.size()), 2});
        p.variables.push_back(var(uniform(1, 3), 12, std::nullopt));
        p.rows.push_back(row(t, Sense::Equal, uniform(-1, 1)));
      } else {
        for (auto& term : t) term.second = -term.second;
        p.rows.push_back(row(t, Sense::Even, uniform(-3, 1)));
      }
    }
    const auto brute = bruteForce(p, n);
    const SolveResult r = solveProblem(p);
    if (!brute) {
      // The conflict alone has no point either. (The general method is not asked: lp_solve's
      // branch and bound cannot refute parity through its relaxations and runs to its limit.)
      ++infeasible;
      ASSERT_EQ(r.status, SolveStatus::Infeasible);
      ASSERT_FALSE(r.conflictRows.empty());
      Problem conflict = p;
      conflict.rows.clear();
      for (int c : r.conflictRows) conflict.rows.push_back(p.rows[static_cast<size_t>(c)]);
      EXPECT_FALSE(bruteForce(conflict, n).has_value());
      continue;
    }
    const SolveResult general = solveProblem(p, generalMethodOnly());
    SCOPED_TRACE(problemToJson(p));
    ASSERT_EQ(r.status, SolveStatus::Optimal);
    ASSERT_EQ(general.status, SolveStatus::Optimal);
    EXPECT_TRUE(checkSolution(p, r.x).none());
    EXPECT_EQ(compareRatioVectors(r.ratios, *brute), 0);
    EXPECT_EQ(compareRatioVectors(general.ratios, *brute), 0);
    ++feasible;
    // Every part is decided exactly without the general search: by presolve alone, the ideal
    // point or the join.
    bool exactly = true;
    for (const ComponentReport& c : r.componentReports)
      exactly = exactly && (c.method == "parity join" || c.method == "ideal point" ||
                            c.method == "each variable alone");
    EXPECT_TRUE(exactly);
    joined += r.componentsJoined > 0;
    // Problems whose optimum is not the parity-only optimum needed the range branching.
    Problem parityOnly = p;
    for (ProblemVariable& v : parityOnly.variables)
      if (!v.goal) v.lo = -100, v.hi = 100;
    for (ProblemRow& pr : parityOnly.rows)
      if (pr.sense == Sense::Even) pr.rhs -= 100;
    const SolveResult relaxed = solveProblem(parityOnly);
    rangesBind +=
        relaxed.status == SolveStatus::Optimal && compareRatioVectors(relaxed.ratios, r.ratios) < 0;
  }
  EXPECT_GT(feasible, 250);
  EXPECT_GT(joined, 80);  // the others' ideal point keeps the rows
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(rangesBind, 20);
  std::cout << joined << " solved as T-joins, " << rangesBind << " with a binding minimum sum, "
            << infeasible << " infeasible\n";
}

TEST(ParityJoin, CubitPavedProblemsAreOptimalAndNoWorseThanIIA) {
  for (const char* name :
       {"1583197986982", "scale_fin_pave1_AA", "scale_fin_pave1_CC", "scale_fin_pave4_AA",
        "scale_fin_pave4_BB", "scale_fin_pave4_CC", "scale_fin_pave4_DD"}) {
    SCOPED_TRACE(name);
    const Problem p = readProblemFile(iastudio::test::cubitProblem(name));
    const SolveResult r = solveProblem(p);
    ASSERT_EQ(r.status, SolveStatus::Optimal);
    // pave1's whole goals are its optimum (the ideal point); the others need the join.
    for (const ComponentReport& c : r.componentReports)
      EXPECT_TRUE(c.method == "parity join" || c.method == "ideal point" ||
                  c.method == "each variable alone")
          << c.method;
    EXPECT_TRUE(checkSolution(p, r.x).none());
    EXPECT_LE(compareRatioVectors(r.ratios, ratioVector(p, iastudio::test::iiaSolution(name))), 0);
  }
}

namespace {

/// A Cubit problem with goals from a seeded random length and size (seed 7), solved in 30 s at
/// most: every row kept, one part, and the parity join its method.
std::pair<Problem, SolveResult> solvedPerturbed(const char* name) {
  Problem p = bench::perturbGoals(readProblemFile(iastudio::test::cubitProblem(name)), 7);
  SolveOptions o;
  o.timeLimitSeconds = 30;
  SolveResult r = solveProblem(p, o);
  EXPECT_TRUE(checkSolution(p, r.x).none());
  EXPECT_EQ(r.componentReports.size(), 1U);
  if (!r.componentReports.empty()) {
    EXPECT_EQ(r.componentReports[0].method.rfind("parity join", 0), 0U)
        << r.componentReports[0].method;
  }
  return {std::move(p), std::move(r)};
}

}  // namespace

TEST(ParityJoin, ManyDistinctGoalsAreProvedOptimalByCancellingTheJoinsImprovingCycles) {
  // Perturbed goals give ~1300 distinct ratios: too many for exact weights, and hundreds of odd
  // rows, which pair with near neighbours only; cancelling the join's improving cycles then
  // proves it optimal (join_cycles.h). pave1_CC's part (5,046 classes) is beyond lp_solve's
  // size, where the first point once came from the relaxation instead and the join's was lost.
  for (const char* name : {"scale_fin_pave4_AA", "scale_fin_pave1_CC"}) {
    SCOPED_TRACE(name);
    const auto [p, r] = solvedPerturbed(name);
    ASSERT_EQ(r.status, SolveStatus::Optimal) << r.explanation;
    ASSERT_EQ(r.componentReports.size(), 1U);
    EXPECT_EQ(r.componentReports[0].method, "parity join");
    if (std::string(name) == "scale_fin_pave4_AA") {
      // The general method on its own, given seconds, finds nothing better.
      SolveOptions general = generalMethodOnly();
      general.timeLimitSeconds = 5;
      const SolveResult g = solveProblem(p, general);
      ASSERT_TRUE(g.status == SolveStatus::Optimal || g.status == SolveStatus::Feasible);
      EXPECT_LE(compareRatioVectors(r.ratios, g.ratios), 0);
    }
  }
}

TEST(ParityJoin, NearTiesLeaveTheJoinUnprovedWithItsLargestRatioProved) {
  // pave1_DD's perturbed goals put two ratios within the tolerance of each other (1.15417100772
  // and 1.15417100706) where a cycle could hide behind them: the point is not claimed optimal;
  // its largest ratio is, by the level bound.
  const auto [p, r] = solvedPerturbed("scale_fin_pave1_DD");
  ASSERT_EQ(r.status, SolveStatus::Feasible) << r.explanation;
  EXPECT_NEAR(r.ratios.front(), r.provedLowerBound, 1e-9);
}

TEST(ParityJoin, AJoinTheClockStopsClaimsNeitherAnOptimumNorThatNoneExists) {
  // The perturbed pave1_AA needs the join (its ideal point breaks parities). With its deadline
  // gone every stage stops, so the root has no relaxation: that must read as no point, never as
  // a proof that no join exists; with time, the same part has its point.
  const Problem p =
      bench::perturbGoals(readProblemFile(iastudio::test::cubitProblem("scale_fin_pave1_AA")), 7);
  const Presolved pre = presolve(p);
  ASSERT_FALSE(pre.infeasible);
  ASSERT_TRUE(parityJoinApplies(pre.problem));
  SearchLimits gone;
  gone.deadline = SolveClock::now() - std::chrono::seconds(1);
  const ParityJoinResult stopped = solveParityJoin(pre.problem, gone);
  EXPECT_EQ(stopped.status, ParityJoinStatus::NoPoint);
  EXPECT_TRUE(stopped.x.empty());
  SearchLimits ample;
  ample.deadline = SolveClock::now() + std::chrono::seconds(30);
  const ParityJoinResult done = solveParityJoin(pre.problem, ample);
  EXPECT_TRUE(done.status == ParityJoinStatus::Optimal || done.status == ParityJoinStatus::Stopped);
  EXPECT_EQ(done.x.size(), pre.problem.vars.size());
}
