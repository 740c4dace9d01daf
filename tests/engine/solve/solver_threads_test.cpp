// The solver on several threads (cmake/tsan.sh runs this suite under ThreadSanitizer): parts
// solved by two workers give the answers of one, lp_solve models solved at once on two threads
// give the answers they give one at a time, a shared SolveCache serves both workers, and an
// interrupt set from another thread stops every worker.

#include <gtest/gtest.h>

#include <atomic>
#include <random>
#include <thread>

#include "generators/problem_generators.h"
#include "iastudio/solve_cache.h"
#include "iastudio/solver.h"
#include "solve/ilp.h"

using namespace iastudio;

namespace {

/// A generated assembly of several parts, large enough (over 2,000 row terms) that the solver
/// hands its parts to two workers.
Problem severalParts() { return bench::assemblyProblem(30, 3, 15); }

/// A random small integer program with a planted point: rows of 2-5 terms over 12 columns
/// (every third an equality, the others ">=" with some slack), a goal-like objective.
IlpModel randomIlp(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> column(0, 11), coefficient(-3, 3), value(1, 30), slack(0, 6);
  IlpModel m;
  std::vector<int> planted;
  for (int j = 0; j < 12; ++j) m.addColumn(1, 30, true), planted.push_back(value(rng));
  for (int r = 0; r < 9; ++r) {
    IlpRow row;
    const int terms = 2 + r % 4;
    double at = 0;
    for (int t = 0; t < terms; ++t)
      if (const int a = coefficient(rng)) {
        const int j = column(rng);
        row.terms.push_back({j, a});
        at += a * planted[static_cast<size_t>(j)];
      }
    if (row.terms.empty()) continue;
    if (r % 3 == 0)
      row.lo = row.hi = at;
    else
      row.lo = at - slack(rng);
    m.rows.push_back(row);
  }
  for (int j = 0; j < 12; ++j) m.objective.push_back({j, 1.0 + (j % 5)});
  return m;
}

}  // namespace

TEST(SolverThreads, PartsSolvedByTwoWorkersGetTheAnswersOfOne) {
  const Problem p = severalParts();
  SolveOptions one;
  one.timeLimitSeconds = 300;  // never reached: every part ends on its own
  one.threads = 1;
  SolveOptions two = one;
  two.threads = 2;
  const SolveResult serial = solveProblem(p, one);
  const SolveResult parallel = solveProblem(p, two);
  ASSERT_GE(serial.componentReports.size(), 3u);
  ASSERT_FALSE(serial.x.empty());
  EXPECT_EQ(parallel.status, serial.status);
  EXPECT_EQ(parallel.x, serial.x);
  EXPECT_TRUE(checkSolution(p, parallel.x).none());
}

TEST(SolverThreads, LpSolveModelsSolvedAtOnceOnTwoThreadsGetTheirOwnAnswers) {
  // lp_solve keeps its state per model; two threads each building and solving their own models
  // at the same time must get exactly what each model gets alone.
  constexpr unsigned kModels = 24;
  std::vector<IlpResult> alone;
  for (unsigned s = 0; s < kModels; ++s) alone.push_back(solveIlp(randomIlp(s), SearchLimits{}));
  std::vector<IlpResult> together(kModels);
  std::atomic<unsigned> next{0};
  auto worker = [&] {
    for (unsigned s; (s = next++) < kModels;) together[s] = solveIlp(randomIlp(s), SearchLimits{});
  };
  std::thread helper(worker);
  worker();
  helper.join();
  int optimal = 0;
  for (unsigned s = 0; s < kModels; ++s) {
    EXPECT_EQ(together[s].status, alone[s].status) << "model " << s;
    if (alone[s].status != IlpStatus::Optimal) continue;
    ++optimal;
    EXPECT_DOUBLE_EQ(together[s].objective, alone[s].objective) << "model " << s;
  }
  EXPECT_EQ(optimal, static_cast<int>(kModels));  // each has its planted point
}

TEST(SolverThreads, ACacheSharedByTwoWorkersReturnsEveryProvedPart) {
  const Problem p = severalParts();
  SolveCache cache;
  SolveOptions o;
  o.timeLimitSeconds = 300;
  o.threads = 2;
  o.cache = &cache;
  const SolveResult first = solveProblem(p, o);
  ASSERT_GT(cache.size(), 0u);
  const SolveResult again = solveProblem(p, o);
  EXPECT_EQ(again.x, first.x);
  int proved = 0, reused = 0;
  for (const ComponentReport& c : first.componentReports)
    proved += c.status == SolveStatus::Optimal;
  for (const ComponentReport& c : again.componentReports) reused += c.reused;
  EXPECT_EQ(reused, proved);
}

TEST(SolverThreads, AnInterruptFromAnotherThreadStopsBothWorkers) {
  const Problem p = bench::assemblyProblem(120, 6, 17);
  std::atomic<bool> stop{false};
  SolveOptions o;
  o.timeLimitSeconds = 600;
  o.threads = 2;
  o.interrupt = &stop;
  SolveResult r;
  std::thread solver([&] { r = solveProblem(p, o); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  stop = true;
  solver.join();
  EXPECT_TRUE(r.interrupted);
  if (!r.x.empty()) {
    EXPECT_TRUE(checkSolution(p, r.x).none());
  }
}
