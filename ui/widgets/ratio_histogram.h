#pragma once
// The quality picture: the engine's histogram of f (iastudio/ratio_histogram.h) as bars, each
// split into curves with more intervals than their goal and the rest. Clicking a bar picks its
// curves.

#include <QWidget>
#include <vector>

#include "iastudio/ratio_histogram.h"

namespace iastudio::ui {

class RatioHistogram : public QWidget {
  Q_OBJECT

 public:
  explicit RatioHistogram(QWidget* parent = nullptr);
  /// The goals of `system` against `intervals` (by curve id - 1); empty intervals or a null
  /// system clear the picture.
  void show(const ConstraintSystem* system, const std::vector<long>& intervals);

  [[nodiscard]] int binCount() const { return static_cast<int>(bins_.size()); }
  /// The curves in bin `bin`, ascending.
  [[nodiscard]] const std::vector<Id>& binCurves(int bin) const;
  /// How many of them have more intervals than their goal.
  [[nodiscard]] int coarserIn(int bin) const;
  /// The bar of bin `bin` on the widget (empty when the bin is empty), and the bin under a point
  /// (-1 for none).
  [[nodiscard]] QRect barRect(int bin) const;
  [[nodiscard]] int binAt(QPoint p) const;
  /// "1.2-1.35" style labels.
  [[nodiscard]] QString binLabel(int bin) const;

  [[nodiscard]] QSize sizeHint() const override { return {420, 180}; }

 signals:
  /// The user clicked a bar: its curves (ascending).
  void curvesPicked(std::vector<iastudio::Id> curves);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  bool event(QEvent* event) override;  ///< tooltips

 private:
  [[nodiscard]] QRect plotArea() const;

  std::vector<RatioBin> bins_;
  int total_ = 0;
};

}  // namespace iastudio::ui
