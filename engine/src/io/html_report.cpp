#include "iastudio/html_report.h"

#include <algorithm>
#include <sstream>

#include "iastudio/curve_limits.h"
#include "iastudio/ratio.h"
#include "iastudio/ratio_histogram.h"

namespace iastudio {

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// The bins as bars, red for curves with more intervals than their goal, blue for the rest (the
/// GUI's colours).
std::string histogramSvg(const std::vector<RatioBin>& bins) {
  constexpr int kWidth = 640, kHeight = 220, kLeft = 20, kBottom = 30, kTop = 24;
  size_t most = 1;
  for (const RatioBin& b : bins) most = std::max(most, b.curves.size());
  const double slot = static_cast<double>(kWidth - 2 * kLeft) / static_cast<double>(bins.size());
  const double plot = kHeight - kBottom - kTop;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<line x1=\"" << kLeft << "\" y1=\"" << kHeight - kBottom << "\" x2=\"" << kWidth - kLeft
    << "\" y2=\"" << kHeight - kBottom << "\" stroke=\"black\"/>\n";
  for (size_t b = 0; b < bins.size(); ++b) {
    const double x = kLeft + slot * static_cast<double>(b) + slot * 0.12, w = slot * 0.76;
    const double h = plot * static_cast<double>(bins[b].curves.size()) / static_cast<double>(most);
    const double coarser = bins[b].curves.empty()
                               ? 0
                               : h * bins[b].coarser / static_cast<double>(bins[b].curves.size());
    const double base = kHeight - kBottom;
    if (!bins[b].curves.empty()) {
      s << "<rect class=\"finer\" x=\"" << x << "\" y=\"" << base - h << "\" width=\"" << w
        << "\" height=\"" << h - coarser << "\" fill=\"#2166ac\"/>\n";
      s << "<rect class=\"coarser\" x=\"" << x << "\" y=\"" << base - coarser << "\" width=\"" << w
        << "\" height=\"" << coarser << "\" fill=\"#b2182b\"/>\n";
      s << "<text x=\"" << x + w / 2 << "\" y=\"" << base - h - 4 << "\" text-anchor=\"middle\">"
        << bins[b].curves.size() << "</text>\n";
    }
    s << "<text x=\"" << x + w / 2 << "\" y=\"" << kHeight - kBottom + 16
      << "\" text-anchor=\"middle\">" << escaped(ratioBinLabel(bins[b])) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace

std::string solveReportHtml(const Model& model, const ConstraintSystem& system,
                            const ModelSolution& solution) {
  const SolveResult& r = solution.result;
  const bool solved = r.x.size() == system.curves.size();
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << escaped(model.source()) << ": interval assignment</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
       "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}"
       "td.text,th.text{text-align:left}</style>\n</head>\n<body>\n";
  s << "<h1>" << escaped(model.source()) << "</h1>\n";
  s << "<p id=\"status\">" << escaped(solveStatusName(r.status)) << " in " << r.seconds << " s";
  if (!r.ratios.empty()) s << ", max f " << r.ratios.front();
  s << "; " << model.curves().size() << " curves, " << system.rows.size() << " rows, "
    << system.sweeps.size() << " swept volumes</p>\n";
  for (const std::string& reason : system.unswept)
    s << "<p class=\"unswept\">unswept: " << escaped(reason) << "</p>\n";
  if (!solved) {
    s << "<h2>No intervals</h2>\n<pre id=\"explanation\">" << escaped(r.explanation)
      << "</pre>\n</body>\n</html>\n";
    return s.str();
  }
  s << "<h2>Curves by f</h2>\n<p>f is the ratio of assigned intervals to goal (at least 1); red: "
       "more intervals than the goal, blue: as many or fewer.</p>\n"
    << histogramSvg(ratioHistogram(system, r.x));
  // The worst curves first, ties by id.
  std::vector<Id> order;
  for (const CurveGoal& g : system.curves) order.push_back(g.curve);
  auto f = [&](Id c) { return goalRatio(system.curves[c].goal, intervalOf(r.x, c)); };
  std::stable_sort(order.begin(), order.end(), [&](Id a, Id b) { return f(a) > f(b); });
  s << "<h2>Worst curves and what limits them</h2>\n<table id=\"worst\">\n"
       "<tr><th>curve</th><th>goal</th><th>intervals</th><th>f</th>"
       "<th class=\"text\">limited by</th></tr>\n";
  for (size_t k = 0; k < std::min(order.size(), kReportWorstCurves); ++k) {
    const CurveLimits l = curveLimits(system, r.x, order[k]);
    if (l.direction == 0 && l.ratio <= 1) break;  // the rest are at their goals
    std::string limits;
    if (l.direction == 0) limits = "nothing: its best count";
    for (const CurveLimit& c : l.limits)
      limits += (limits.empty() ? "" : "<br>") + std::to_string(l.assigned + c.step) + ": " +
                escaped(c.row ? system.row(c.row).text : "its bound") + " <i>(" + escaped(c.why) +
                ")</i>";
    s << "<tr><td>" << order[k] << "</td><td>" << l.goal << "</td><td>" << l.assigned << "</td><td>"
      << l.ratio << "</td><td class=\"text\">" << limits << "</td></tr>\n";
  }
  s << "</table>\n<h2>Every curve</h2>\n<table id=\"curves\">\n"
       "<tr><th>curve</th><th class=\"text\">geometry</th><th>length</th><th>goal</th>"
       "<th class=\"text\">firmness</th><th>intervals</th><th>f</th></tr>\n";
  for (const Curve& c : model.curves()) {
    const CurveGoal& g = system.curves[c.id];
    s << "<tr><td>" << c.id << "</td><td class=\"text\">" << escaped(c.geometry) << "</td><td>"
      << c.length << "</td><td>" << g.goal << "</td><td class=\"text\">" << firmnessName(g.firmness)
      << "</td><td>" << intervalOf(r.x, c.id) << "</td><td>" << f(c.id) << "</td></tr>\n";
  }
  s << "</table>\n</body>\n</html>\n";
  return s.str();
}

}  // namespace iastudio
