#pragma once
// Every constraint row of the model with its provenance, and what the reduction made of it
// (redundant rows are greyed). Selecting a row asks the view to draw its curves thick. The user's
// own rows ("c2 + c3 >= c4 + 4") are added and removed here.

#include <QWidget>
#include <memory>

#include "iastudio/constraint_system.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace iastudio::ui {

class ConstraintsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ConstraintsPanel(QWidget* parent = nullptr);
  /// Shows the rows of this system (null: none), which the panel keeps for the rows' curves.
  void show(std::shared_ptr<const ConstraintSystem> system);
  /// Selects the row with this id (as a click would).
  void selectRow(int rowId);
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] QLabel* summary() const { return summary_; }
  [[nodiscard]] QLineEdit* newConstraint() const { return newRow_; }
  [[nodiscard]] QPushButton* addButton() const { return add_; }
  [[nodiscard]] QPushButton* removeButton() const { return remove_; }

 signals:
  /// The curves of the selected row (empty when nothing is selected).
  void rowCurvesSelected(std::vector<iastudio::Id> curves);
  /// The text typed for a new user row (the engine checks it).
  void userConstraintAdded(QString text);
  /// The 1-based number of the user row to remove ("user constraint N").
  void userConstraintRemoved(int number);

 private:
  std::shared_ptr<const ConstraintSystem> system_;
  QLabel* summary_;
  QTableWidget* table_;
  QLineEdit* newRow_;
  QPushButton* add_;
  QPushButton* remove_;
  /// The user constraint number of the selected row, 0 when it is not a user row.
  [[nodiscard]] int selectedUserConstraint() const;
};

}  // namespace iastudio::ui
