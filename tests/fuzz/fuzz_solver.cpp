// libFuzzer harness: the bytes choose a small interval problem (2-5 variables with bounds and
// goals, 1-4 rows of =, <=, >= and even with coefficients -3..3), small enough to enumerate every
// integer point. The solver's answer must agree with the enumeration: infeasible exactly when no
// point exists, optimal only with the lexicographically smallest ratio vector, a feasible answer
// never better than that and always keeping every row and bound.

#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <vector>

#include "iastudio/problem.h"
#include "iastudio/ratio.h"
#include "iastudio/solver.h"

namespace {

using namespace iastudio;

Problem problemFrom(FuzzedDataProvider& in) {
  Problem p;
  p.name = "fuzz";
  const int n = in.ConsumeIntegralInRange(2, 5);
  for (int j = 0; j < n; ++j) {
    ProblemVariable v;
    v.lo = in.ConsumeIntegralInRange<long>(1, 3);
    v.hi = *v.lo + in.ConsumeIntegralInRange<long>(0, 7);
    if (in.ConsumeBool()) v.goal = 0.5 + in.ConsumeIntegralInRange(1, 24) * 0.5;
    v.name = "x" + std::to_string(j + 1);
    p.variables.push_back(v);
  }
  const int rows = in.ConsumeIntegralInRange(1, 4);
  for (int r = 0; r < rows; ++r) {
    ProblemRow row;
    for (int j = 0; j < n; ++j) {
      const long c = in.ConsumeIntegralInRange<long>(-3, 3);
      if (c != 0 && in.ConsumeBool()) row.terms.push_back({j, c});
    }
    if (row.terms.empty()) row.terms.push_back({r % n, 1});
    row.sense = static_cast<Sense>(in.ConsumeIntegralInRange(0, 3));
    row.rhs = in.ConsumeIntegralInRange<long>(-12, 24);
    row.name = "row " + std::to_string(r + 1);
    p.rows.push_back(row);
  }
  return p;
}

std::vector<double> ratiosOf(const Problem& p, const std::vector<long>& x) {
  std::vector<double> ratios;
  for (size_t j = 0; j < x.size(); ++j)
    if (p.variables[j].goal) ratios.push_back(goalRatio(*p.variables[j].goal, x[j]));
  return sortedDecreasing(ratios);
}

/// The lexicographically best ratio vector over every integer point, nullopt when none exists.
std::optional<std::vector<double>> bestByEnumeration(const Problem& p) {
  std::vector<long> x;
  for (const ProblemVariable& v : p.variables) x.push_back(*v.lo);
  std::optional<std::vector<double>> best;
  for (;;) {
    bool holds = true;
    for (const ProblemRow& row : p.rows) holds = holds && rowHolds(row, x);
    if (holds) {
      std::vector<double> r = ratiosOf(p, x);
      if (!best || compareRatioVectors(r, *best) < 0) best = std::move(r);
    }
    size_t j = 0;  // the next point, odometer-wise
    for (; j < x.size() && x[j] == *p.variables[j].hi; ++j) x[j] = *p.variables[j].lo;
    if (j == x.size()) return best;
    ++x[j];
  }
}

[[noreturn]] void finding(const std::string& what) {
  std::cerr << "solver disagrees with enumeration: " << what << "\n";
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzedDataProvider in(data, size);
  const Problem problem = problemFrom(in);
  SolveOptions options;
  options.timeLimitSeconds = 2;
  options.threads = 1;
  const SolveResult result = solveProblem(problem, options);
  const std::optional<std::vector<double>> best = bestByEnumeration(problem);
  switch (result.status) {
    case SolveStatus::Infeasible:
      if (best) finding("called infeasible, but a point exists");
      break;
    case SolveStatus::Optimal:
    case SolveStatus::Feasible: {
      if (!best) finding("returned a point where none exists");
      if (!checkSolution(problem, result.x).none()) finding("its point breaks a row or bound");
      const int order = compareRatioVectors(ratiosOf(problem, result.x), *best, 1e-6);
      if (order < 0) finding("its point is better than every point");
      if (result.status == SolveStatus::Optimal && order != 0)
        finding("called optimal, but a better point exists");
      break;
    }
    case SolveStatus::NoSolutionInTime:
      break;
    case SolveStatus::Error:
      finding("error: " + result.explanation);
  }
  return 0;
}
