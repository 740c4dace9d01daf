#include "polyline_point.h"

namespace iastudio::ui {

Vec3 pointAlong(const std::vector<Vec3>& line, double fraction, const Vec3& fallback) {
  double total = 0;
  for (size_t i = 1; i < line.size(); ++i) total += norm(line[i] - line[i - 1]);
  double left = fraction * total;
  for (size_t i = 1; i < line.size(); ++i) {
    const double span = norm(line[i] - line[i - 1]);
    if (span > 0 && span >= left) return line[i - 1] + (left / span) * (line[i] - line[i - 1]);
    left -= span;
  }
  return total > 0 ? line.back() : fallback;
}

}  // namespace iastudio::ui
