// What the solver promises under pressure (solver.h): every answer checked, an honest status when
// time runs out, parts solved on their own time so a slow one does not spoil a quick one, and an
// interrupt that stops a running solve.

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "generators/problem_generators.h"
#include "iastudio/solver.h"
#include "solve/component_solver.h"

using namespace iastudio;

namespace {

/// A large generated assembly (thousands of variables, one big part).
Problem largeAssembly() { return bench::assemblyProblem(120, 6, 17); }

/// A small part whose optimum is not its ideal point: a = b + c with goals 10, 3, 3.
void addTJunction(Problem& p) {
  const int first = static_cast<int>(p.variables.size());
  for (double g : {10.0, 3.0, 3.0}) {
    ProblemVariable v;
    v.lo = 1, v.goal = g, v.name = "t" + std::to_string(p.variables.size());
    p.variables.push_back(v);
  }
  ProblemRow r;
  r.terms = {{first, 1}, {first + 1, -1}, {first + 2, -1}};
  r.name = "t-junction";
  p.rows.push_back(r);
}

}  // namespace

TEST(SolverLimits, ATimeLimitedSolveReturnsACheckedPointOrSaysItHasNone) {
  const Problem p = largeAssembly();
  SolveOptions o;
  o.timeLimitSeconds = 0.3;
  const auto began = std::chrono::steady_clock::now();
  const SolveResult r = solveProblem(p, o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_LT(seconds, 5.0);  // far from a hang (the bench measures the real overshoot)
  if (r.x.empty()) {
    EXPECT_EQ(r.status, SolveStatus::NoSolutionInTime);
    EXPECT_NE(r.explanation.find("no point found in time for the part of"), std::string::npos);
  } else {
    EXPECT_TRUE(r.status == SolveStatus::Feasible || r.status == SolveStatus::Optimal);
    EXPECT_TRUE(checkSolution(p, r.x).none());
    EXPECT_GE(r.ratios.front(), r.provedLowerBound * (1 - 1e-9));
  }
  for (const ComponentReport& c : r.componentReports) {
    if (c.status == SolveStatus::Feasible) {
      EXPECT_GE(c.maxF, c.provedLowerBound * (1 - 1e-9));
    }
  }
}

TEST(SolverLimits, ASlowPartDoesNotSpoilAQuickOne) {
  Problem p = largeAssembly();
  addTJunction(p);
  SolveOptions o;
  o.timeLimitSeconds = 0.5;
  const SolveResult r = solveProblem(p, o);
  // The T-junction is its own part, solved first (parts go smallest first) and proved.
  bool found = false;
  for (const ComponentReport& c : r.componentReports) {
    if (c.name.rfind("t", 0) == 0) {
      found = true;
      EXPECT_EQ(c.status, SolveStatus::Optimal) << c.method;
      EXPECT_NEAR(c.maxF, 4.0 / 3.0, 1e-9);
    }
  }
  EXPECT_TRUE(found);
  if (!r.x.empty()) {
    const size_t a = p.variables.size() - 3;
    EXPECT_EQ(r.x[a], 8);
    EXPECT_EQ(r.x[a + 1], 4);
    EXPECT_EQ(r.x[a + 2], 4);
  }
}

TEST(SolverLimits, AnInterruptStopsARunningSolve) {
  const Problem p = largeAssembly();
  std::atomic<bool> stop{false};
  SolveOptions o;
  o.timeLimitSeconds = 600;
  o.interrupt = &stop;
  SolveResult r;
  const auto began = std::chrono::steady_clock::now();
  std::thread solver([&] { r = solveProblem(p, o); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  stop = true;
  solver.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  EXPECT_LT(seconds, 10.0);
  EXPECT_TRUE(r.interrupted);
  EXPECT_NE(r.status, SolveStatus::Optimal);  // it cannot have finished a proof of all of it
  if (!r.x.empty()) {
    EXPECT_TRUE(checkSolution(p, r.x).none());
  }
}

TEST(SolverLimits, NumbersOutsideTheDocumentedRangeAreRefusedNamingThem) {
  Problem p;
  ProblemVariable v;
  v.lo = 1, v.hi = 1L << 45, v.goal = 2, v.name = "x0";
  p.variables = {v};
  SolveResult r = solveProblem(p);
  EXPECT_EQ(r.status, SolveStatus::Error);
  EXPECT_NE(r.explanation.find("x0: bound"), std::string::npos);
  p.variables[0].hi = 10;
  ProblemRow row;
  row.terms = {{0, 1L << 40}};
  row.name = "row 0";
  p.rows = {row};
  r = solveProblem(p);
  EXPECT_EQ(r.status, SolveStatus::Error);
  EXPECT_NE(r.explanation.find("row 0: coefficient"), std::string::npos);
}

TEST(SolverLimits, ASmallPartIsProvedEvenWithItsShareOfTheTimeGone) {
  // A part solved first among large ones gets a share of microseconds: on a loaded machine it is
  // gone before the part's first point. The T-junction a = b + c (goals 10, 3, 3) is still proved.
  SearchProblem p;
  for (double g : {10.0, 3.0, 3.0}) {
    SearchVariable v;
    v.lo = 1;
    v.goals.push_back({g, 1, 0});
    p.vars.push_back(v);
  }
  SearchRow r;
  r.terms = {{0, 1}, {1, -1}, {2, -1}};
  r.lo = r.hi = 0;
  p.rows.push_back(r);
  SearchLimits gone;
  gone.deadline = SolveClock::now() - std::chrono::seconds(1);
  const ComponentOutcome out = solveComponent(p, gone, ComponentOptions{});
  EXPECT_EQ(out.status, SolveStatus::Optimal) << out.method;
  EXPECT_EQ(out.x, (std::vector<long>{8, 4, 4}));
}

TEST(SolverLimits, WithNoTimeAtAllALargeProblemIsNamedAsNotPresolvedAndHasNoPoint) {
  const Problem p = bench::assemblyProblem(250, 8, 18);  // 20,632 variables
  SolveOptions o;
  o.timeLimitSeconds = 0;
  const SolveResult r = solveProblem(p, o);
  EXPECT_EQ(r.status, SolveStatus::NoSolutionInTime);
  EXPECT_TRUE(r.x.empty());
  bool named = false;
  for (const ComponentReport& c : r.componentReports)
    if (c.method == "not presolved in time") {
      named = true;
      EXPECT_EQ(c.status, SolveStatus::NoSolutionInTime);
      EXPECT_GT(c.variables, 1000);
    }
  EXPECT_TRUE(named);
  EXPECT_NE(r.explanation.find("no point found in time for the part of"), std::string::npos);
}
