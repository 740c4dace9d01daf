#pragma once
// The status bar's solve indicator: "solving... 1.2 s [Cancel]" while a solve runs (after 0.2 s,
// so quick solves do not flicker), and after a solve the time limit stopped or the user
// cancelled, what that means in words with a button to go on ("Solve for 80 s"); a solve that
// ended early without a proof says so, with no button (more time would not change it).

#include <QWidget>

class QLabel;
class QPushButton;
class QTimer;

namespace iastudio {
struct ModelSolution;
}

namespace iastudio::ui {

class SolveRunner;

class SolveIndicator : public QWidget {
  Q_OBJECT

 public:
  explicit SolveIndicator(SolveRunner* runner, QWidget* parent = nullptr);
  /// What the indicator says now (for tests).
  [[nodiscard]] QString text() const;
  [[nodiscard]] QPushButton* cancelButton() const { return cancel_; }
  [[nodiscard]] QPushButton* continueButton() const { return continue_; }

 signals:
  /// The user asked to solve again with this time limit (seconds).
  void continueRequested(double timeLimit);

 private:
  void tick();
  void showOutcome(const ModelSolution& solution);

  SolveRunner* runner_;
  QLabel* label_;
  QPushButton* cancel_;
  QPushButton* continue_;
  QTimer* timer_;
  double nextLimit_ = 0;
};

}  // namespace iastudio::ui
