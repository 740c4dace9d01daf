// Our strong-branching search (solve/strong_branching.h) and the warm relaxation under it
// (solve/ilp.h): against enumeration on seeded random programs, with free columns as parity
// helpers (the case where lp_solve's warm re-solves misreported INFEASIBLE).

#include "solve/strong_branching.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "solve/ilp.h"

using namespace iastudio;

namespace {

/// 2-5 bounded integer columns, 1-4 rows of coefficients in [-3, 3], and with some luck a
/// parity row "sum - 2k = residue" over a free helper k, appended last.
struct RandomProgram {
  IlpModel model;
  int bounded = 0;
  std::vector<int> parityTerms;  ///< columns of the parity row, empty when there is none
  int residue = 0;
};

RandomProgram randomProgram(std::mt19937& rng) {
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  RandomProgram p;
  p.bounded = pick(2, 5);
  for (int j = 0; j < p.bounded; ++j) {
    const int lo = pick(-3, 2);
    p.model.addColumn(lo, lo + pick(0, 5), true);
  }
  const int rows = pick(1, 4);
  for (int r = 0; r < rows; ++r) {
    IlpRow row;
    for (int j = 0; j < p.bounded; ++j)
      if (const int a = pick(-3, 3); a != 0 && pick(0, 2) > 0) row.terms.push_back({j, a});
    if (row.terms.empty()) row.terms.push_back({0, 1});
    const int centre = pick(-6, 6), kind = pick(0, 2);
    row.lo = kind == 1 ? -kUnbounded : centre;
    row.hi = kind == 2 ? kUnbounded : kind == 0 ? centre : centre + pick(0, 4);
    p.model.rows.push_back(row);
  }
  if (pick(0, 1) == 1) {
    IlpRow parity;
    for (int j = 0; j < p.bounded; ++j)
      if (pick(0, 1) == 1) parity.terms.push_back({j, 1}), p.parityTerms.push_back(j);
    if (!p.parityTerms.empty()) {
      p.residue = pick(0, 1);
      const int k = p.model.addColumn(-kUnbounded, kUnbounded, true);
      parity.terms.push_back({k, -2});
      parity.lo = parity.hi = p.residue;
      p.model.rows.push_back(parity);
    }
  }
  for (int j = 0; j < p.bounded; ++j) p.model.objective.push_back({j, pick(-2, 2)});
  return p;
}

/// Whether integer values of the bounded columns keep every row but the parity row, and that.
bool keeps(const RandomProgram& p, const std::vector<long>& x) {
  for (const IlpRow& row : p.model.rows) {
    bool helper = false;
    double sum = 0;
    for (const auto& [c, a] : row.terms) {
      if (c >= p.bounded)
        helper = true;
      else
        sum += a * static_cast<double>(x[static_cast<size_t>(c)]);
    }
    if (helper) continue;
    if (sum < row.lo || sum > row.hi) return false;
  }
  if (p.parityTerms.empty()) return true;
  long sum = 0;
  for (int j : p.parityTerms) sum += x[static_cast<size_t>(j)];
  return ((sum - p.residue) % 2 + 2) % 2 == 0;
}

bool anyPoint(const RandomProgram& p, std::vector<long>& x, int j) {
  if (j == p.bounded) return keeps(p, x);
  for (long v = static_cast<long>(p.model.lo[static_cast<size_t>(j)]);
       v <= static_cast<long>(p.model.hi[static_cast<size_t>(j)]); ++v) {
    x[static_cast<size_t>(j)] = v;
    if (anyPoint(p, x, j + 1)) return true;
  }
  return false;
}

}  // namespace

TEST(StrongBranching, AgreesWithEnumerationOnFiveHundredRandomPrograms) {
  std::mt19937 rng(20261225);
  int feasible = 0, infeasible = 0, withParity = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const RandomProgram p = randomProgram(rng);
    std::vector<long> x(static_cast<size_t>(p.bounded));
    const bool exists = anyPoint(p, x, 0);
    const IlpResult r = strongBranchingPoint(p.model, SearchLimits{});
    withParity += p.parityTerms.empty() ? 0 : 1;
    if (!exists) {
      ++infeasible;
      EXPECT_EQ(r.status, IlpStatus::Infeasible) << "trial " << trial;
      continue;
    }
    ++feasible;
    ASSERT_EQ(r.status, IlpStatus::Optimal) << "trial " << trial;
    std::vector<long> point(static_cast<size_t>(p.bounded));
    for (int j = 0; j < p.bounded; ++j) {
      const double v = r.x[static_cast<size_t>(j)];
      EXPECT_NEAR(v, std::round(v), 1e-6) << "trial " << trial;
      point[static_cast<size_t>(j)] = std::lround(v);
      EXPECT_GE(point[static_cast<size_t>(j)], p.model.lo[static_cast<size_t>(j)]);
      EXPECT_LE(point[static_cast<size_t>(j)], p.model.hi[static_cast<size_t>(j)]);
    }
    EXPECT_TRUE(keeps(p, point)) << "trial " << trial;
  }
  // Both answers, and the parity helper, each well represented.
  EXPECT_GT(feasible, 100);
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(withParity, 150);
}

TEST(StrongBranching, AWarmRelaxationAgreesWithAFreshOneAsBoundsTurnFiniteAndBack) {
  // 30 columns in [0, 10], 16 rows of 3-5 terms, 8 parity rows over free helpers: relaxations
  // under bounds that move helpers between free and finite and narrow the others, each against
  // a fresh model of the same bounds (lp_solve's own warm re-solve disagreed on such steps).
  std::mt19937 rng(7);
  auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  IlpModel m;
  for (int j = 0; j < 30; ++j) m.addColumn(0, 10, false);
  for (int r = 0; r < 24; ++r) {
    IlpRow row;
    for (int t = pick(3, 5); t > 0; --t) row.terms.push_back({pick(0, 29), pick(0, 1) ? 1 : -1});
    if (r >= 16) {
      row.terms.push_back({m.addColumn(-kUnbounded, kUnbounded, false), -2});
      row.lo = row.hi = pick(0, 1);
    } else {
      row.lo = pick(-8, 8), row.hi = row.lo + pick(0, 6);
    }
    m.rows.push_back(row);
  }
  for (int j = 0; j < 30; ++j) m.objective.push_back({j, pick(1, 3)});
  WarmRelaxation warm(m, SearchLimits{});
  IlpModel fresh = m;
  int infeasible = 0, solved = 0;
  for (int step = 0; step < 400; ++step) {
    if (step % 20 == 0) fresh.lo = m.lo, fresh.hi = m.hi;  // back to the start now and then
    for (int change = pick(1, 3); change > 0; --change) {
      const size_t c = static_cast<size_t>(pick(0, static_cast<int>(m.lo.size()) - 1));
      if (c >= 30) {
        fresh.lo[c] = pick(0, 2) ? -kUnbounded : pick(-6, 4);
        fresh.hi[c] = pick(0, 2) ? kUnbounded : std::max(fresh.lo[c], 0.0) + pick(0, 4);
      } else if (pick(0, 1)) {
        fresh.hi[c] = std::max(fresh.lo[c], fresh.hi[c] - pick(1, 3));
      } else {
        fresh.lo[c] = std::min(fresh.hi[c], fresh.lo[c] + pick(1, 3));
      }
    }
    const IlpResult expected = solveIlp(fresh, SearchLimits{});
    std::vector<double> point;
    const WarmRelaxation::Outcome got = warm.solve(fresh.lo, fresh.hi, point);
    ASSERT_NE(got, WarmRelaxation::Outcome::Stopped) << "step " << step;
    EXPECT_EQ(got == WarmRelaxation::Outcome::Infeasible, expected.status == IlpStatus::Infeasible)
        << "step " << step;
    (got == WarmRelaxation::Outcome::Infeasible ? infeasible : solved) += 1;
  }
  EXPECT_GT(infeasible, 40);
  EXPECT_GT(solved, 40);
}

TEST(StrongBranching, APassedDeadlineStopsItWithoutAnAnswer) {
  IlpModel m;
  const int x = m.addColumn(0, 10, true), y = m.addColumn(0, 10, true);
  m.rows.push_back({{{x, 2}, {y, 2}}, 7, 7});
  SearchLimits limits;
  limits.deadline = SolveClock::now() - std::chrono::seconds(1);
  const IlpResult r = strongBranchingPoint(m, limits);
  EXPECT_EQ(r.status, IlpStatus::TimeLimit);
  EXPECT_TRUE(r.x.empty());
}

TEST(StrongBranching, AnEvenSumWithAnOddRightHandSideHasNoPoint) {
  // 2x + 2y = 7 relaxes to a segment; every branch closes, the answer is "none".
  IlpModel m;
  const int x = m.addColumn(0, 10, true), y = m.addColumn(0, 10, true);
  m.rows.push_back({{{x, 2}, {y, 2}}, 7, 7});
  EXPECT_EQ(strongBranchingPoint(m, SearchLimits{}).status, IlpStatus::Infeasible);
}
