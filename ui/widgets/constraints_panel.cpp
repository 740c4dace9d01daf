#include "constraints_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <set>

namespace iastudio::ui {

namespace {
/// The row id cell: sorts as a number (QTableWidgetItem compares text: "10" before "9").
class RowIdItem : public QTableWidgetItem {
 public:
  explicit RowIdItem(int id) : QTableWidgetItem(QString::number(id)), id_(id) {}
  bool operator<(const QTableWidgetItem& other) const override {
    // Sorting thousands of rows compares ids, not texts read back as numbers.
    if (const auto* row = dynamic_cast<const RowIdItem*>(&other)) return id_ < row->id_;
    return id_ < other.text().toInt();
  }

 private:
  int id_;
};
}  // namespace

ConstraintsPanel::ConstraintsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  summary_ = new QLabel(this);
  layout->addWidget(summary_);
  table_ = new QTableWidget(0, 4, this);
  table_->setHorizontalHeaderLabels({tr("#"), tr("kind"), tr("reduction"), tr("row")});
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setStretchLastSection(true);
  // Column widths from the first rows and those in view, not from every one of thousands (the
  // text column stretches anyway): measuring all was most of a model's table fill.
  table_->horizontalHeader()->setResizeContentsPrecision(200);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 4);
  table_->setSortingEnabled(true);  // by id (numerically), kind, reduction state or text
  table_->sortByColumn(0, Qt::AscendingOrder);
  layout->addWidget(table_);
  auto* editRow = new QHBoxLayout;
  newRow_ = new QLineEdit(this);
  newRow_->setObjectName("newConstraint");
  newRow_->setPlaceholderText(tr("user constraint, e.g. c2 + c3 >= c4 + 4"));
  newRow_->setToolTip(
      tr("A row over curves: cN or curve N, whole coefficients, =, <= or >= "
         "(c2 + c3 >= c4 + 4, 2*c7 = c9)"));
  add_ = new QPushButton(tr("Add"), this);
  add_->setToolTip(tr("Adds the user constraint typed on the left"));
  remove_ = new QPushButton(tr("Remove"), this);
  remove_->setEnabled(false);
  remove_->setToolTip(tr("Removes the selected user constraint"));
  editRow->addWidget(newRow_, 1);
  editRow->addWidget(add_);
  editRow->addWidget(remove_);
  layout->addLayout(editRow);
  auto addTyped = [this] {
    const QString text = newRow_->text().trimmed();
    if (!text.isEmpty()) emit userConstraintAdded(text);
  };
  connect(add_, &QPushButton::clicked, this, addTyped);
  connect(newRow_, &QLineEdit::returnPressed, this, addTyped);
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (const int number = selectedUserConstraint()) emit userConstraintRemoved(number);
  });
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    std::vector<Id> curves;
    const auto selected = table_->selectedItems();
    if (system_ && !selected.isEmpty()) {
      const int id = table_->item(selected.front()->row(), 0)->text().toInt();
      for (const Term& t : system_->row(id).terms) curves.push_back(t.curve);
    }
    remove_->setEnabled(selectedUserConstraint() != 0);
    emit rowCurvesSelected(curves);
  });
}

int ConstraintsPanel::selectedUserConstraint() const {
  const auto selected = table_->selectedItems();
  if (!system_ || selected.isEmpty()) return 0;
  const int id = table_->item(selected.front()->row(), 0)->text().toInt();
  const Provenance& origin = system_->row(id).origin;
  return origin.kind == RowKind::User ? static_cast<int>(origin.entity) : 0;
}

void ConstraintsPanel::show(std::shared_ptr<const ConstraintSystem> shared) {
  // A goal edit's system has the rows shown (constraint_system.h's structure): the table stays
  // (refilling it was 27 ms of a goal edit on plate-holes-1000, on the GUI thread).
  if (shared && system_ && shared->structure == system_->structure) {
    system_ = std::move(shared);
    return;
  }
  system_ = std::move(shared);
  const ConstraintSystem* system = system_.get();
  const QSignalBlocker block(table_);
  table_->setSortingEnabled(false);  // rows would move while they are filled
  table_->setRowCount(0);
  remove_->setEnabled(false);
  if (!system) {
    summary_->clear();
    return;
  }
  const Reduction& r = system->reduction;
  summary_->setText(tr("%1 rows; %2 equalities: %3 independent, %4 redundant%5")
                        .arg(system->rows.size())
                        .arg(r.equalityRows)
                        .arg(r.independent.size())
                        .arg(r.redundant.size())
                        .arg(r.consistent() ? QString() : tr("; INCONSISTENT")));
  const std::set<int> redundant(r.redundant.begin(), r.redundant.end());
  const std::set<int> conflict(r.conflict.begin(), r.conflict.end());
  table_->setRowCount(static_cast<int>(system->rows.size()));  // at once, not a row at a time
  int i = 0;
  for (const ConstraintRow& row : system->rows) {
    QString status = row.sense == Sense::Equal ? tr("kept") : tr("inequality");
    if (redundant.count(row.id)) status = tr("redundant");
    if (conflict.count(row.id)) status = tr("conflict");
    const QString cells[] = {QString::number(row.id),
                             QString::fromStdString(rowKindName(row.origin.kind)), status,
                             QString::fromStdString(row.text)};
    for (int c = 0; c < 4; ++c) {
      QTableWidgetItem* item = c == 0 ? new RowIdItem(row.id) : new QTableWidgetItem(cells[c]);
      if (redundant.count(row.id)) item->setForeground(QColor(150, 150, 150));
      if (conflict.count(row.id)) item->setForeground(QColor(180, 20, 20));
      table_->setItem(i, c, item);
    }
    ++i;
  }
  table_->resizeColumnsToContents();
  // Sorts at once by the order the user chose (the header keeps it): one sort, not two.
  table_->setSortingEnabled(true);
}

void ConstraintsPanel::selectRow(int rowId) {
  for (int i = 0; i < table_->rowCount(); ++i)
    if (table_->item(i, 0)->text().toInt() == rowId) table_->selectRow(i);
}

}  // namespace iastudio::ui
