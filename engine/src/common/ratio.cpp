#include "iastudio/ratio.h"

#include <algorithm>
#include <functional>

namespace iastudio {

std::vector<double> sortedDecreasing(std::vector<double> ratios) {
  std::sort(ratios.begin(), ratios.end(), std::greater<>());
  return ratios;
}

int compareRatioVectors(const std::vector<double>& a, const std::vector<double>& b,
                        double tolerance) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    if (const int c = compareRatios(a[i], b[i], tolerance); c != 0) return c;
  return a.size() == b.size() ? 0 : (a.size() < b.size() ? -1 : 1);
}

}  // namespace iastudio
