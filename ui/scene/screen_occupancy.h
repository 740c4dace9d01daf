#pragma once
// The parts of the picture that labels already cover, so that the next label goes only where it
// covers none: rectangles in pixels, bucketed on a coarse grid (a label is tested against the
// few placed in the cells it spans, not against all of them).

#include <vector>

namespace iastudio::ui {

/// A rectangle in pixels, [x0, x1) x [y0, y1).
struct ScreenRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  [[nodiscard]] bool overlaps(const ScreenRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

class ScreenOccupancy {
 public:
  /// A picture of `width` x `height` pixels, bucketed in cells of `cell` pixels.
  ScreenOccupancy(int width, int height, int cell = 64);

  /// Whether `r` lies in the picture and overlaps nothing placed.
  [[nodiscard]] bool fits(const ScreenRect& r) const;
  /// Marks `r` as covered (whether or not it fits: a label that must be drawn still covers).
  void place(const ScreenRect& r);
  /// fits(r), and then place(r).
  bool tryPlace(const ScreenRect& r);

 private:
  template <typename F>
  void forCells(const ScreenRect& r, F&& f) const;

  int width_, height_, cell_, columns_, cellRows_;
  std::vector<std::vector<ScreenRect>> cells_;
};

}  // namespace iastudio::ui
