#include "iastudio/ratio.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace iastudio {

double goalRatio(double goal, long x) {
  const double v = static_cast<double>(x);
  return x <= 0 ? std::numeric_limits<double>::infinity() : (v >= goal ? v / goal : goal / v);
}

std::vector<double> sortedDecreasing(std::vector<double> ratios) {
  std::sort(ratios.begin(), ratios.end(), std::greater<>());
  return ratios;
}

int compareRatios(double a, double b, double tolerance) {
  if (a == b) return 0;
  const double scale = std::max({1.0, std::abs(a), std::abs(b)});
  if (std::isinf(a) || std::isinf(b) || std::abs(a - b) > tolerance * scale) return a < b ? -1 : 1;
  return 0;
}

int compareRatioVectors(const std::vector<double>& a, const std::vector<double>& b,
                        double tolerance) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (const int c = compareRatios(a[i], b[i], tolerance); c != 0) return c;
  return a.size() == b.size() ? 0 : (a.size() < b.size() ? -1 : 1);
}

}  // namespace iastudio
