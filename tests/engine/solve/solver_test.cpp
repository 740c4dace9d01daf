// The solver against hand-checked fixtures and against brute-force enumeration of the exact
// lexicographic optimum on 500 seeded random problems with at most 8 variables.

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>

#include "generators/problem_generators.h"
#include "iastudio/constraint_system.h"
#include "iastudio/examples.h"
#include "iastudio/model_problem.h"
#include "iastudio/problem.h"
#include "iastudio/problem_json.h"
#include "iastudio/solver.h"
#include "solve/presolve.h"

using namespace iastudio;

namespace {

ProblemVariable var(long lo, std::optional<long> hi, std::optional<double> goal) {
  ProblemVariable v;
  v.lo = lo;
  v.hi = hi;
  v.goal = goal;
  return v;
}

ProblemRow row(std::vector<std::pair<int, long>> terms, Sense sense, long rhs) {
  ProblemRow r;
  r.terms = std::move(terms);
  r.sense = sense;
  r.rhs = rhs;
  r.name = "row";
  return r;
}

/// The lexicographic optimum by enumeration of every point in the bounds (all finite).
std::optional<std::vector<double>> bruteForce(const Problem& p) {
  const size_t n = p.variables.size();
  std::vector<long> x(n);
  std::optional<std::vector<double>> best;
  std::function<void(size_t)> walk = [&](size_t j) {
    if (j == n) {
      if (!checkSolution(p, x).none()) return;
      const auto f = ratioVector(p, x);
      if (!best || compareRatioVectors(f, *best) < 0) best = f;
      return;
    }
    for (long v = *p.variables[j].lo; v <= *p.variables[j].hi; ++v) {
      x[j] = v;
      walk(j + 1);
    }
  };
  walk(0);
  return best;
}

}  // namespace

TEST(Solver, TheIdealPointWinsWhenTheRowsAllowIt) {
  Problem p;
  p.variables = {var(1, std::nullopt, 4.0), var(1, std::nullopt, 4.0), var(1, std::nullopt, 7.0)};
  p.rows = {row({{0, 1}, {1, -1}}, Sense::Equal, 0)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(r.x, (std::vector<long>{4, 4, 7}));
  EXPECT_EQ(r.ratios, (std::vector<double>{1, 1, 1}));
}

TEST(Solver, TheProvedFloorOnTheLargestRatioCountsFixedCurvesAndProvedParts) {
  // x0 fixed at 10 with goal 2 (ratio 5, in every point); x1 = x2 + x3 with goals 9, 3, 3 (an
  // optimum of ratio 1.125 at 8 = 4 + 4, say); x4 alone.
  Problem p;
  p.variables = {var(10, 10, 2.0), var(1, std::nullopt, 9.0), var(1, std::nullopt, 3.0),
                 var(1, std::nullopt, 3.0), var(1, std::nullopt, 6.0)};
  p.rows = {row({{1, 1}, {2, -1}, {3, -1}}, Sense::Equal, 0)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_DOUBLE_EQ(r.ratios.front(), 5);
  EXPECT_DOUBLE_EQ(r.provedLowerBound, 5);  // was 1: the fixed curve was in no part
  // Without the fixed curve the floor is the proved part's own largest ratio.
  p.variables[0].hi = std::nullopt, p.variables[0].lo = 1;
  const SolveResult free = solveProblem(p);
  ASSERT_EQ(free.status, SolveStatus::Optimal);
  EXPECT_GT(free.ratios.front(), 1);
  EXPECT_DOUBLE_EQ(free.provedLowerBound, free.ratios.front());
}

TEST(Solver, TheLexicographicAndTheSumObjectivesDisagree) {
  // a + b = 10 (goals 3, 3) and c = a (goal 8). The lexicographic optimum a = 5 has ratios
  // (5/3, 5/3, 8/5), sum 4.93; the smallest sum of ratios is at a = 7: (7/3, 1, 8/7), sum 4.48, but
  // a worst ratio of 7/3. High fidelity takes the first: no curve strays far from its goal.
  Problem p;
  p.variables = {var(1, 20, 3.0), var(1, 20, 3.0), var(1, 20, 8.0)};
  p.rows = {row({{0, 1}, {1, 1}}, Sense::Equal, 10), row({{0, 1}, {2, -1}}, Sense::Equal, 0)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(r.x, (std::vector<long>{5, 5, 5}));
  double bestSum = 1e300;
  long bestA = 0;
  for (long a = 1; a <= 9; ++a) {
    const std::vector<double> f = ratioVector(p, {a, 10 - a, a});
    const double sum = f[0] + f[1] + f[2];
    if (sum < bestSum) bestSum = sum, bestA = a;
  }
  EXPECT_EQ(bestA, 7);
  EXPECT_GT(ratioVector(p, {7, 3, 7}).front(), r.ratios.front());
  const auto brute = bruteForce(p);
  ASSERT_TRUE(brute.has_value());
  EXPECT_EQ(compareRatioVectors(r.ratios, *brute), 0);
}

TEST(Solver, ParityRowsNeedEvenSumsOfAtLeastFour) {
  Problem p;
  p.variables = {var(1, std::nullopt, 1.0), var(1, std::nullopt, 1.0), var(1, std::nullopt, 1.0)};
  p.rows = {row({{0, 1}, {1, 1}, {2, 1}}, Sense::Even, 0)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_TRUE(checkSolution(p, r.x).none());
  EXPECT_EQ(r.x[0] + r.x[1] + r.x[2], 4);  // one curve goes to 2: ratios (2, 1, 1)
  EXPECT_EQ(r.ratios, (std::vector<double>{2, 1, 1}));
}

TEST(Solver, BoundsAreRespectedEvenAgainstTheGoal) {
  Problem p;
  p.variables = {var(5, 9, 2.0), var(1, 3, 10.0)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(r.x, (std::vector<long>{5, 3}));
}

TEST(Solver, InfeasibleProblemsAreExplainedByAnIrreducibleSet) {
  Problem p;
  p.variables = {var(1, std::nullopt, 2.0), var(1, std::nullopt, 2.0), var(1, std::nullopt, 2.0),
                 var(1, 1, std::nullopt)};
  p.rows = {row({{0, 1}, {1, -1}}, Sense::Equal, 0), row({{1, 1}, {2, -1}}, Sense::Equal, 0),
            row({{0, 1}, {2, -1}}, Sense::Equal, 1), row({{3, 1}}, Sense::LessEqual, 5)};
  p.rows[0].name = "a = b", p.rows[1].name = "b = c", p.rows[2].name = "a = c + 1",
  p.rows[3].name = "d <= 5";
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_EQ(r.conflictRows, (std::vector<int>{0, 1, 2}));  // the harmless row is not named
  EXPECT_EQ(r.explanation, "a = b\nb = c\na = c + 1\n");
}

// A submap's i row and its non-overlap row (seen on a random part): with every variable
// unbounded above, bounds propagation never meets the contradiction b <= -1, which only the two
// rows together give; the LP relaxation proves it at once.
TEST(Solver, RowsThatContradictOnlyInCombinationOverUnboundedVariablesAreProvedInfeasible) {
  Problem p;
  for (double goal : {2.0, 3.0, 2.0, 2.0, 5.0}) p.variables.push_back(var(1, std::nullopt, goal));
  p.variables[1].name = "b";
  p.rows = {row({{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, -1}}, Sense::Equal, 0),
            row({{0, 1}, {2, 1}, {3, 1}, {4, -1}}, Sense::GreaterEqual, 1),
            row({{0, 1}}, Sense::LessEqual, 1000)};
  p.rows[0].name = "a + b + c + d = e", p.rows[1].name = "a + c + d >= e + 1";
  SolveOptions options;
  options.timeLimitSeconds = 30;
  const SolveResult r = solveProblem(p, options);
  ASSERT_EQ(r.status, SolveStatus::Infeasible) << solveStatusName(r.status);
  EXPECT_EQ(r.conflictRows, (std::vector<int>{0, 1}));
  EXPECT_EQ(r.conflictVariables, (std::vector<int>{1}));
}

TEST(Solver, RowsThatRefuteThemselvesOrCombineIntoZeroEqualsKAreNamedAtOnce) {
  // 2 a + 2 b = 3 has no integer point (gcd 2 does not divide 3): the row alone.
  Problem odd;
  odd.variables = {var(1, 9, 2.0), var(1, 9, 2.0)};
  odd.rows = {row({{0, 2}, {1, 2}}, Sense::Equal, 3)};
  odd.rows[0].name = "2a + 2b = 3";
  SolveResult r = solveProblem(odd);
  ASSERT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_EQ(r.explanation, "2a + 2b = 3\n");
  // a + b = 2 and a + b + c = 5 give c = 3, but c is fixed at 2; d = a is not involved.
  Problem fixed;
  fixed.variables = {var(1, 9, 1.0), var(1, 9, 1.0), var(2, 2, std::nullopt), var(1, 9, 1.0)};
  fixed.variables[2].name = "c";
  fixed.rows = {row({{0, 1}, {1, 1}}, Sense::Equal, 2), row({{0, 1}, {3, -1}}, Sense::Equal, 0),
                row({{0, 1}, {1, 1}, {2, 1}}, Sense::Equal, 5)};
  fixed.rows[0].name = "a + b = 2", fixed.rows[1].name = "d = a",
  fixed.rows[2].name = "a + b + c = 5";
  r = solveProblem(fixed);
  ASSERT_EQ(r.status, SolveStatus::Infeasible);
  EXPECT_EQ(r.explanation, "a + b = 2\na + b + c = 5\nc bounds [2, 2]\n");
}

TEST(Solver, AgreesWithBruteForceOn500RandomProblems) {
  std::mt19937 rng(5150);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int feasible = 0, infeasible = 0, multiLevel = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p;
    const int n = uniform(1, 8);
    const long top = n <= 5 ? 7 : 4;
    for (int j = 0; j < n; ++j) {
      const bool hasGoal = uniform(0, 5) > 0;
      p.variables.push_back(
          var(1, top, hasGoal ? std::optional<double>(uniform(2, 16) / 4.0) : std::nullopt));
    }
    const int rows = uniform(0, 3);
    for (int r = 0; r < rows; ++r) {
      std::vector<std::pair<int, long>> terms;
      for (int j = 0; j < n; ++j)
        if (uniform(0, 2) == 0) terms.push_back({j, uniform(0, 1) ? 1 : -1});
      if (terms.empty()) terms.push_back({uniform(0, n - 1), 1});
      const int sense = uniform(0, 3);
      const long rhs = uniform(-2, 3);
      p.rows.push_back(
          row(terms, static_cast<Sense>(sense), sense == 3 ? uniform(-1, 1) * 2 : rhs));
    }
    const auto brute = bruteForce(p);
    const SolveResult r = solveProblem(p);
    if (!brute) {
      ++infeasible;
      EXPECT_EQ(r.status, SolveStatus::Infeasible);
      continue;
    }
    ++feasible;
    ASSERT_EQ(r.status, SolveStatus::Optimal);
    EXPECT_TRUE(checkSolution(p, r.x).none());
    EXPECT_EQ(compareRatioVectors(r.ratios, *brute), 0);
    if (brute->size() > 1 && (*brute)[0] > (*brute)[1]) ++multiLevel;
  }
  EXPECT_GT(feasible, 250);
  EXPECT_GT(infeasible, 20);
  EXPECT_GT(multiLevel, 50);
  std::cout << feasible << " feasible (" << multiLevel << " with distinct top ratios), "
            << infeasible << " infeasible\n";
}

TEST(Solver, EveryExampleSolvesOptimallyWithEveryRowHeld) {
  for (const char* name : {"through-hole-block", "blind-hole-block", "cam-shaft", "plate-holes-16",
                           "fig10-target-hole", "fig11-a", "fig11-b", "fig11-c", "l-block",
                           "bolted-plates", "stacked-blocks-4"}) {
    SCOPED_TRACE(name);
    const Model m = buildExample(name);
    Settings settings;
    for (const SweepSpec& d : intendedSweeps(m)) settings.sweeps[d.volume] = d;
    const ConstraintSystem system = buildConstraintSystem(m, settings);
    const SolveResult r = solveProblem(problemFromSystem(m, system));
    ASSERT_EQ(r.status, SolveStatus::Optimal);
    for (const ConstraintRow& row : system.rows) EXPECT_TRUE(row.satisfiedBy(r.x)) << row.text;
    for (const SurfaceAnalysis& a : system.surfaces)
      EXPECT_FALSE(findSubmapOverlap(m, a, r.x).has_value());
    // Every curve within a factor 1.5 of its goal on these well-proportioned parts.
    EXPECT_LT(r.ratios.front(), 1.5);
  }
}

TEST(Solver, AgreesWithBruteForceOn500RandomMixedProblems) {
  // Rows of every sense over 2 to 6 of at most 8 variables, coefficients +-1 and +-2, bounds of
  // every shape, some variables fixed, some without goals; each infeasible one's conflict must
  // itself have no point.
  std::mt19937 rng(8128);
  auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  int feasible = 0, infeasible = 0, fixedSeen = 0, evenRows = 0;
  for (int trial = 0; trial < 500; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Problem p;
    const int n = uniform(2, 8);
    for (int j = 0; j < n; ++j) {
      const long lo = uniform(0, 2), hi = lo + uniform(n <= 5 ? 2 : 1, n <= 5 ? 6 : 3);
      const bool fixed = uniform(0, 9) == 0;
      fixedSeen += fixed;
      const std::optional<double> g =
          uniform(0, 6) > 0 ? std::optional<double>(uniform(2, 24) / 4.0) : std::nullopt;
      p.variables.push_back(var(fixed ? lo + 1 : lo, fixed ? lo + 1 : hi, g));
      p.variables.back().name = "x" + std::to_string(j);
    }
    const int rows = uniform(1, 4);
    for (int r = 0; r < rows; ++r) {
      std::vector<int> columns(static_cast<size_t>(n));
      for (int j = 0; j < n; ++j) columns[static_cast<size_t>(j)] = j;
      std::shuffle(columns.begin(), columns.end(), rng);
      const int size = uniform(2, std::min(6, n));
      columns.resize(static_cast<size_t>(size));
      std::sort(columns.begin(), columns.end());
      std::vector<std::pair<int, long>> terms;
      for (int j : columns) {
        const int c = uniform(0, 5);
        terms.push_back({j, c == 0 ? 2 : c == 1 ? -2 : c <= 3 ? 1 : -1});
      }
      const auto sense = static_cast<Sense>(uniform(0, 3));
      evenRows += sense == Sense::Even;
      p.rows.push_back(row(terms, sense, uniform(-3, 4)));
      p.rows.back().name = "row " + std::to_string(r);
    }
    const auto brute = bruteForce(p);
    const SolveResult r = solveProblem(p);
    if (!brute) {
      ++infeasible;
      ASSERT_EQ(r.status, SolveStatus::Infeasible);
      ASSERT_FALSE(r.conflictRows.empty() && r.conflictVariables.empty());
      Problem conflict = p;
      conflict.rows.clear();
      for (int c : r.conflictRows) conflict.rows.push_back(p.rows[static_cast<size_t>(c)]);
      EXPECT_FALSE(bruteForce(conflict).has_value());
      continue;
    }
    ++feasible;
    ASSERT_EQ(r.status, SolveStatus::Optimal) << problemToJson(p);
    EXPECT_TRUE(checkSolution(p, r.x).none());
    EXPECT_EQ(compareRatioVectors(r.ratios, *brute), 0) << problemToJson(p);
  }
  EXPECT_GT(feasible, 120);
  EXPECT_GT(infeasible, 50);
  EXPECT_GT(fixedSeen, 100);
  EXPECT_GT(evenRows, 200);
  std::cout << feasible << " feasible, " << infeasible << " infeasible, " << fixedSeen
            << " fixed variables, " << evenRows << " even rows\n";
}

TEST(Solver, AClassThatKeepsAMemberAtZeroOrBelowStillBalancesItsOtherGoals) {
  // Found by a campaign of random files against enumeration: 3 x0 + 3 x1 - 2 x2 = 5 with x2 = 2
  // makes x0 = 3 - x1, one class; x1 in [-2, 0] keeps its ratio infinite in every point, and the
  // best point balances x0 alone (x0 = 4 for goal 4.121). It was reported optimal at x0 = 5.
  Problem p;
  p.variables = {var(0, std::nullopt, 4.121), var(-2, 0, 5.75), var(1, 4, 3.515)};
  p.rows = {row({{0, 3}, {1, 3}, {2, -2}}, Sense::Equal, 5), row({{2, 2}}, Sense::Equal, 4),
            row({{2, -1}}, Sense::LessEqual, 1),
            row({{0, -2}, {1, 1}, {2, -1}}, Sense::GreaterEqual, -16)};
  const SolveResult r = solveProblem(p);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(r.x, (std::vector<long>{4, -1, 2}));
  Problem cut = p;
  cut.variables[0].hi = 40;
  const auto brute = bruteForce(cut);
  ASSERT_TRUE(brute.has_value());
  EXPECT_EQ(compareRatioVectors(r.ratios, *brute), 0);
}

TEST(Solver, ACurveInfiniteInEveryPointLeavesTheOthersProvedOptimal) {
  // Found by the campaign of random files: x2 = 0 and, through the paved rows' parities (x1 is
  // even, so x3 is), x3 <= 0: two infinite ratios in every point. Proving the rest optimal needs
  // x3 = 1 refuted, which takes the parity of x1 (known, not fixed) through a row that
  // elimination has made an equality; it was left unproved after 0.6 s.
  Problem p;
  p.variables = {var(1, 4, 8.73), var(1, std::nullopt, 1.146), var(0, 0, 2.11), var(-2, 1, 8.532)};
  p.rows = {row({{1, 1}}, Sense::Even, 0), row({{0, 1}, {1, 2}, {2, -1}, {3, -1}}, Sense::Even, 13),
            row({{0, -2}, {1, 1}, {2, 1}, {3, 1}}, Sense::Even, -6),
            row({{0, -1}, {1, -1}, {2, 3}, {3, -2}}, Sense::LessEqual, -6)};
  SolveOptions o;
  o.timeLimitSeconds = 5;
  const SolveResult r = solveProblem(p, o);
  ASSERT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_TRUE(checkSolution(p, r.x).none());
  Problem cut = p;
  cut.variables[1].hi = 40;
  const auto brute = bruteForce(cut);
  ASSERT_TRUE(brute.has_value());
  EXPECT_EQ(compareRatioVectors(r.ratios, *brute), 0);
}

TEST(Solver, AGoallessColumnUnboundedWhereItHelpsItsRowsIsProvedAsBruteForceFindsIt) {
  // A curve with no goal and no upper bound in rows it only helps by growing (a lower-bounded or
  // paved face's row) left the exact searches an endless branch: random-unit-local-30-1006 was
  // unproved after 0.6 s. Presolve caps it; here every answer against enumeration with the
  // column cut at 60, beyond any row's need (rows over three columns in [1, 4]).
  std::mt19937 rng(29);
  auto uniform = [&](long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng); };
  int capped = 0, feasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Problem p;
    for (int j = 0; j < 3; ++j) p.variables.push_back(var(1, 4, 0.5 + 0.5 * uniform(1, 8)));
    p.variables.push_back(var(1, std::nullopt, std::nullopt));
    for (long k = uniform(1, 3); k > 0; --k) {
      std::vector<std::pair<int, long>> terms;
      for (int j = 0; j < 3; ++j)
        if (uniform(0, 1)) terms.push_back({j, uniform(1, 2) * (uniform(0, 1) ? 1 : -1)});
      terms.push_back({3, uniform(0, 3) ? 1 : -1});
      const long pick = uniform(0, 5);
      const Sense sense = pick == 0   ? Sense::Equal
                          : pick == 1 ? Sense::LessEqual
                          : pick <= 3 ? Sense::GreaterEqual
                                      : Sense::Even;
      p.rows.push_back(row(terms, sense, sense == Sense::Even ? uniform(0, 1) : uniform(-6, 12)));
    }
    capped += presolve(p).sizes.capped > 0;
    Problem cut = p;
    cut.variables[3].hi = 60;
    const auto brute = bruteForce(cut);
    SolveOptions o;
    o.timeLimitSeconds = 5;
    const SolveResult r = solveProblem(p, o);
    if (!brute) {
      EXPECT_EQ(r.status, SolveStatus::Infeasible) << problemToJson(p);
      continue;
    }
    ++feasible;
    ASSERT_EQ(r.status, SolveStatus::Optimal) << problemToJson(p);
    EXPECT_TRUE(checkSolution(p, r.x).none());
    EXPECT_EQ(compareRatioVectors(r.ratios, *brute), 0) << problemToJson(p);
  }
  EXPECT_GT(capped, 50);
  EXPECT_GT(feasible, 200);
  std::cout << capped << " capped, " << feasible << " feasible of 400\n";
}

TEST(Solver, ProvesTheOptimumOfRandomSparseRowsNoWorseThanTheirPlantedPoint) {
  // Rows of every sense with no model behind them (bench --set random), 60 variables, unit and
  // general coefficients: each answer checked, no worse than the planted point, and proved (the
  // level method's work: before it, 11 of bench --set random's 12 were left unproved).
  int proved = 0;
  for (uint32_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    bench::RandomShape shape;
    shape.variables = 60, shape.seed = seed, shape.unitCoefficients = seed % 2 == 0;
    const bench::GeneratedProblem g = bench::randomProblem(shape);
    ASSERT_TRUE(checkSolution(g.problem, g.planted).none());
    SolveOptions o;
    o.timeLimitSeconds = 30;
    const SolveResult r = solveProblem(g.problem, o);
    ASSERT_FALSE(r.x.empty());
    EXPECT_TRUE(checkSolution(g.problem, r.x).none());
    EXPECT_LE(compareRatioVectors(r.ratios, ratioVector(g.problem, g.planted)), 0);
    proved += r.status == SolveStatus::Optimal;
  }
  EXPECT_EQ(proved, 8);
}

TEST(Solver, GeneratedAssembliesWithPavedPartsOfHundredsOfClassesAreProvedOptimal) {
  // Assemblies of 30 blocks in 3 layers with pinned curves (bench --set mixed): their paved
  // parts of a few hundred classes get their first point from the parity lift, tried before the
  // dive from the goals at that size. Each answer checked, proved, and no worse than the planted
  // point.
  for (uint32_t seed = 15; seed < 18; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    bench::AssemblyShape shape;
    shape.blocksPerLayer = 30, shape.layers = 3, shape.seed = seed;
    const bench::GeneratedProblem g = bench::assemblyProblem(shape);
    ASSERT_TRUE(checkSolution(g.problem, g.planted).none());
    SolveOptions o;
    o.timeLimitSeconds = 30;
    const SolveResult r = solveProblem(g.problem, o);
    ASSERT_EQ(r.status, SolveStatus::Optimal);
    EXPECT_TRUE(checkSolution(g.problem, r.x).none());
    EXPECT_LE(compareRatioVectors(r.ratios, ratioVector(g.problem, g.planted)), 0);
  }
}
