#pragma once
// Every curve in one sortable, filterable table: id, length, goal, assigned, f, firmness, bounds,
// the schemes of the surfaces using it. A filter line takes text to search and conditions of a
// numeric column against a number ("f > 1.5, goal >= 3 pave"); "Fixed only" keeps curves with a
// hard count. Selecting rows selects their
// curves in the view; bulk edits (goal, fix at the assigned count, clear) act on every selected
// curve as one undoable step (the main window applies them).

#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

#include "iastudio/constraint_system.h"
#include "iastudio/topology.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;

namespace iastudio::ui {

class CurveTableModel;
class CurveFilter;

/// A parsed filter: conditions on columns, and words that must appear in the row's text.
struct CurveFilterSpec {
  struct Condition {
    int column = 0;
    QString op;  ///< <, <=, >, >=, =, !=
    double value = 0;
  };
  std::vector<Condition> conditions;
  QStringList words;
  /// Why the text is not a filter ("unknown column 'foo'"), empty when it is one.
  QString error;
};
/// "f > 1.5, goal >= 3 hole": conditions joined by commas or spaces, other words searched.
[[nodiscard]] CurveFilterSpec parseCurveFilter(const QString& text);

class CurveTable : public QWidget {
  Q_OBJECT

 public:
  /// Columns, in order.
  enum Column { Id, Length, Goal, Assigned, F, Firmness, Lo, Hi, Context, ColumnCount };

  explicit CurveTable(QWidget* parent = nullptr);
  /// The model, its constraint system (goals, bounds, schemes) and the intervals shown with
  /// them (by curve id - 1; empty: none yet); nullptrs clear the table.
  void show(const Model* model, const ConstraintSystem* system, const std::vector<long>& intervals);
  /// The solved intervals by curve id - 1 (empty: none yet, or no solution).
  void setIntervals(const std::vector<long>& intervals);
  /// Selects the row of this curve (as a click would not: no signal), scrolling to it.
  void selectCurve(std::optional<iastudio::Id> curve);
  /// Selects the rows of these curves that the filter shows (no signal), scrolling to the first.
  void selectCurves(const std::vector<iastudio::Id>& curves);
  /// The curves of the selected rows, ascending.
  [[nodiscard]] std::vector<iastudio::Id> selectedCurves() const;
  /// Curves shown after filtering, in the table's order.
  [[nodiscard]] std::vector<iastudio::Id> shownCurves() const;

  [[nodiscard]] QTableView* view() const { return view_; }
  [[nodiscard]] QLineEdit* filter() const { return filter_; }
  [[nodiscard]] QCheckBox* fixedOnly() const { return fixedOnly_; }
  [[nodiscard]] QDoubleSpinBox* goalBox() const { return goal_; }
  [[nodiscard]] QPushButton* setGoalButton() const { return setGoal_; }
  [[nodiscard]] QPushButton* fixButton() const { return fix_; }
  [[nodiscard]] QPushButton* clearButton() const { return clear_; }

 signals:
  /// The user selected these curves in the table (ascending; empty: none).
  void curvesSelected(std::vector<iastudio::Id> curves);
  /// Bulk edits of the selected curves.
  void goalRequested(std::vector<iastudio::Id> curves, double goal);
  void fixRequested(std::vector<iastudio::Id> curves);
  void clearRequested(std::vector<iastudio::Id> curves);

 private:
  void applyFilter();
  void updateButtons();

  CurveTableModel* model_;
  CurveFilter* proxy_;
  QTableView* view_;
  QLineEdit* filter_;
  QCheckBox* fixedOnly_;
  QLabel* count_;
  QDoubleSpinBox* goal_;
  QPushButton* setGoal_;
  QPushButton* fix_;
  QPushButton* clear_;
  bool selecting_ = false;  ///< selectCurve is changing the selection: no signal
};

}  // namespace iastudio::ui
