#include "iastudio/ratio_histogram.h"

#include <sstream>

#include "iastudio/ratio.h"

namespace iastudio {

const std::vector<double>& ratioBinEdges() {
  // Fine near 1, where a mesher's choices are; a curve at f >= 3 is badly off whatever it is.
  static const std::vector<double> edges = {1, 1.05, 1.1, 1.2, 1.35, 1.5, 2, 3};
  return edges;
}

std::vector<RatioBin> ratioHistogram(const ConstraintSystem& system,
                                     const std::vector<long>& intervals) {
  const std::vector<double>& edges = ratioBinEdges();
  std::vector<RatioBin> bins(edges.size());
  for (size_t b = 0; b < edges.size(); ++b) {
    bins[b].lo = edges[b];
    bins[b].hi = b + 1 < edges.size() ? edges[b + 1] : 0;
  }
  if (intervals.size() != system.curves.size()) return bins;
  for (const CurveGoal& g : system.curves) {
    const long x = intervalOf(intervals, g.curve);
    const double f = goalRatio(g.goal, x);
    // The last edge at or below f (a tolerance keeps f = 1.05 computed as 1.0499999 in its bin).
    size_t bin = 0;
    for (size_t b = 0; b < edges.size(); ++b)
      if (f >= edges[b] * (1 - 1e-12)) bin = b;
    bins[bin].curves.push_back(g.curve);
    if (static_cast<double>(x) > g.goal) ++bins[bin].coarser;
  }
  return bins;
}

std::string ratioBinLabel(const RatioBin& bin) {
  std::ostringstream s;
  if (bin.hi > 0)
    s << bin.lo << "-" << bin.hi;
  else
    s << ">= " << bin.lo;
  return s.str();
}

}  // namespace iastudio
