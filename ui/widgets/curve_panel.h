#pragma once
// The selected curve: its goal as the engine computed it, and the user's size, interval count,
// firmness and bounds, edited in place.

#include <QWidget>

#include "iastudio/constraint_system.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace iastudio {
struct CurveLimits;
}

namespace iastudio::ui {

class CurvePanel : public QWidget {
  Q_OBJECT

 public:
  explicit CurvePanel(QWidget* parent = nullptr);
  void show(const Model& model, const ConstraintSystem& system, const Settings& settings, Id curve);
  /// The solver's intervals for the shown curve.
  void showIntervals(long intervals);
  /// Why the shown curve has no intervals ("(solving...)", "no intervals: infeasible ...").
  void showNoIntervals(const QString& why);
  /// What holds the shown curve away from its goal (curve_limits.h); showNoIntervals clears it.
  void showLimits(const CurveLimits& limits, const ConstraintSystem& system);
  [[nodiscard]] QLabel* limitsLabel() const { return limits_; }
  [[nodiscard]] QLabel* intervalsLabel() const { return solved_; }

  [[nodiscard]] QDoubleSpinBox* intervalsBox() const { return intervals_; }
  [[nodiscard]] QDoubleSpinBox* sizeBox() const { return size_; }
  [[nodiscard]] QComboBox* firmnessBox() const { return firmness_; }
  [[nodiscard]] QSpinBox* loBox() const { return lo_; }
  [[nodiscard]] QSpinBox* hiBox() const { return hi_; }
  [[nodiscard]] QLabel* goalLabel() const { return goal_; }

 signals:
  /// The user finished an edit: the curve's complete settings as the panel now shows them.
  void edited(iastudio::Id curve, iastudio::CurveSettings settings);

 private:
  void emitEdited();

  Id curve_ = 0;
  bool filling_ = false;
  QLabel* title_;
  QLabel* goal_;
  QLabel* solved_;
  QLabel* limits_;
  QDoubleSpinBox* intervals_;
  QDoubleSpinBox* size_;
  QComboBox* firmness_;
  QSpinBox* lo_;
  QSpinBox* hi_;
};

}  // namespace iastudio::ui
