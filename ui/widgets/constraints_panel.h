#pragma once
// Every constraint row of the model with its provenance, and what the reduction made of it
// (redundant rows are greyed). Selecting a row asks the view to draw its curves thick.

#include <QWidget>

#include "iastudio/constraint_system.h"

class QLabel;
class QTableWidget;

namespace iastudio::ui {

class ConstraintsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ConstraintsPanel(QWidget* parent = nullptr);
  void show(const ConstraintSystem* system);
  /// Selects the row with this id (as a click would).
  void selectRow(int rowId);
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] QLabel* summary() const { return summary_; }

 signals:
  /// The curves of the selected row (empty when nothing is selected).
  void rowCurvesSelected(std::vector<iastudio::Id> curves);

 private:
  const ConstraintSystem* system_ = nullptr;
  QLabel* summary_;
  QTableWidget* table_;
};

}  // namespace iastudio::ui
