// The HTML report of a solve (iastudio/html_report.h) and the histogram it draws
// (iastudio/ratio_histogram.h): what the page says is what the solve found.

#include "iastudio/html_report.h"

#include <gtest/gtest.h>

#include <regex>

#include "iastudio/curve_limits.h"
#include "iastudio/examples.h"
#include "iastudio/ratio.h"
#include "iastudio/ratio_histogram.h"

using namespace iastudio;

namespace {

ConstraintSystem intendedSystem(const Model& m, Settings settings = {}) {
  for (const SweepSpec& d : intendedSweeps(m)) settings.sweeps[d.volume] = d;
  return buildConstraintSystem(m, settings);
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(RatioHistogram, EveryCurveIsInTheBinOfItsRatio) {
  const Model m = buildExample("plate-holes-16");
  Settings settings;
  settings.size = 0.37;  // goals the rows cannot all meet
  const ConstraintSystem system = intendedSystem(m, settings);
  const ModelSolution solution = solveModel(m, system);
  ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
  const std::vector<RatioBin> bins = ratioHistogram(system, solution.result.x);
  ASSERT_EQ(bins.size(), ratioBinEdges().size());
  size_t total = 0, occupied = 0;
  for (const RatioBin& b : bins) {
    int coarser = 0;
    for (Id c : b.curves) {
      const CurveGoal& g = system.curves[c];
      const long x = intervalOf(solution.result.x, c);
      EXPECT_GE(goalRatio(g.goal, x), b.lo * (1 - 1e-9));
      EXPECT_TRUE(b.hi == 0 || goalRatio(g.goal, x) < b.hi) << "curve " << c;
      coarser += static_cast<double>(x) > g.goal;
    }
    EXPECT_EQ(b.coarser, coarser);
    EXPECT_TRUE(std::is_sorted(b.curves.begin(), b.curves.end()));
    total += b.curves.size();
    occupied += !b.curves.empty();
  }
  EXPECT_EQ(total, system.curves.size());
  EXPECT_GE(occupied, 2u);
  EXPECT_EQ(ratioBinLabel(bins[3]), "1.2-1.35");
  EXPECT_EQ(ratioBinLabel(bins.back()), ">= 3");
  for (const RatioBin& b : ratioHistogram(system, {})) EXPECT_TRUE(b.curves.empty());
}

TEST(HtmlReport, ThePageCarriesTheStatusTheBarsTheWorstCurvesAndEveryCurve) {
  const Model m = buildExample("cam-shaft");
  Settings settings;
  settings.curves[1].intervals = 2.6;  // a curve the rows hold away from its goal
  const ConstraintSystem system = intendedSystem(m, settings);
  const ModelSolution solution = solveModel(m, system);
  ASSERT_EQ(solution.result.status, SolveStatus::Optimal);
  const std::string page = solveReportHtml(m, system, solution);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("</html>"), std::string::npos);
  EXPECT_NE(page.find("optimal in"), std::string::npos);
  // One row per curve in the full table, a bar (two rects) per occupied bin.
  const size_t curvesTable = page.find("<table id=\"curves\">");
  ASSERT_NE(curvesTable, std::string::npos);
  EXPECT_EQ(count(page.substr(curvesTable), "<tr><td>"), m.curves().size());
  size_t occupied = 0;
  for (const RatioBin& b : ratioHistogram(system, solution.result.x)) occupied += !b.curves.empty();
  EXPECT_EQ(count(page, "<rect class=\"coarser\""), occupied);
  // The worst curve leads the worst table with its limits, escaped (">=" rows become "&gt;=").
  const size_t worst = page.find("<table id=\"worst\">");
  ASSERT_NE(worst, std::string::npos);
  const CurveLimits l = curveLimits(system, solution.result.x, 1);
  ASSERT_FALSE(l.limits.empty());
  EXPECT_NE(page.find("<tr><td>1</td>", worst), std::string::npos);
  const std::string first = system.row(l.limits.front().row).text;
  EXPECT_NE(page.find(first, worst), std::string::npos) << first;
  EXPECT_EQ(page.find("<script"), std::string::npos);
}

TEST(HtmlReport, AnInfeasibleSolveShowsItsExplanationAndNoTables) {
  const Model m = buildExample("cam-shaft");
  Settings settings;
  settings.curves[1].firmness = Firmness::Hard, settings.curves[1].intervals = 3;
  settings.curves[3].firmness = Firmness::Hard, settings.curves[3].intervals = 5;
  const ConstraintSystem system = intendedSystem(m, settings);
  ModelSolution solution;
  solution.result.status = SolveStatus::Infeasible;
  solution.result.explanation = "surface 1 (map, i): curve 1 = curve 3 <conflict>";
  const std::string page = solveReportHtml(m, system, solution);
  EXPECT_NE(page.find("infeasible"), std::string::npos);
  EXPECT_NE(page.find("curve 1 = curve 3 &lt;conflict&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<table"), std::string::npos);
}
