#include "screen_occupancy.h"

#include <algorithm>
#include <cmath>

namespace iastudio::ui {

ScreenOccupancy::ScreenOccupancy(int width, int height, int cell)
    : width_(std::max(1, width)),
      height_(std::max(1, height)),
      cell_(std::max(1, cell)),
      columns_((width_ + cell_ - 1) / cell_),
      cellRows_((height_ + cell_ - 1) / cell_),
      cells_(static_cast<size_t>(columns_) * static_cast<size_t>(cellRows_)) {}

template <typename F>
void ScreenOccupancy::forCells(const ScreenRect& r, F&& f) const {
  const auto column = [&](double x) {
    return std::clamp(static_cast<int>(std::floor(x / cell_)), 0, columns_ - 1);
  };
  const auto row = [&](double y) {
    return std::clamp(static_cast<int>(std::floor(y / cell_)), 0, cellRows_ - 1);
  };
  for (int j = row(r.y0); j <= row(r.y1); ++j)
    for (int i = column(r.x0); i <= column(r.x1); ++i)
      if (!f(static_cast<size_t>(j) * static_cast<size_t>(columns_) + static_cast<size_t>(i)))
        return;
}

bool ScreenOccupancy::fits(const ScreenRect& r) const {
  if (r.x0 < 0 || r.y0 < 0 || r.x1 > width_ || r.y1 > height_ || r.x1 <= r.x0 || r.y1 <= r.y0)
    return false;
  bool free = true;
  forCells(r, [&](size_t c) {
    for (const ScreenRect& o : cells_[c])
      if (o.overlaps(r)) return free = false;
    return true;
  });
  return free;
}

void ScreenOccupancy::place(const ScreenRect& r) {
  forCells(r, [&](size_t c) {
    cells_[c].push_back(r);
    return true;
  });
}

bool ScreenOccupancy::tryPlace(const ScreenRect& r) {
  if (!fits(r)) return false;
  place(r);
  return true;
}

}  // namespace iastudio::ui
