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

int compareRatioVectors(const std::vector<double>& a, const std::vector<double>& b,
                        double tolerance) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i] == b[i]) continue;
    const double scale = std::max({1.0, std::abs(a[i]), std::abs(b[i])});
    if (std::isinf(a[i]) || std::isinf(b[i]) || std::abs(a[i] - b[i]) > tolerance * scale)
      return a[i] < b[i] ? -1 : 1;
  }
  return a.size() == b.size() ? 0 : (a.size() < b.size() ? -1 : 1);
}

}  // namespace iastudio
