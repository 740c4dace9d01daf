#include "curve_table.h"

#include <QAbstractTableModel>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>
#include <map>

#include "iastudio/ratio.h"
#include "iastudio/scheme.h"
#include "iastudio/settings.h"

namespace iastudio::ui {

namespace {

/// The value a column sorts and filters by (Qt::DisplayRole shows text).
constexpr int kValueRole = Qt::UserRole;

const std::map<QString, int>& filterColumns() {
  static const std::map<QString, int> columns = {
      {"id", CurveTable::Id},      {"length", CurveTable::Length},
      {"goal", CurveTable::Goal},  {"assigned", CurveTable::Assigned},
      {"x", CurveTable::Assigned}, {"f", CurveTable::F},
      {"lo", CurveTable::Lo},      {"hi", CurveTable::Hi}};
  return columns;
}

bool holds(double value, const QString& op, double bound) {
  if (op == "<") return value < bound;
  if (op == "<=") return value <= bound;
  if (op == ">") return value > bound;
  if (op == ">=") return value >= bound;
  if (op == "!=") return value != bound;
  return value == bound;
}

}  // namespace

CurveFilterSpec parseCurveFilter(const QString& text) {
  CurveFilterSpec spec;
  static const QRegularExpression condition(
      R"(([A-Za-z]+)\s*(<=|>=|!=|=|<|>)\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?))");
  QString rest = text;
  for (auto it = condition.globalMatch(text); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    rest.replace(m.captured(0), " ");
    const auto column = filterColumns().find(m.captured(1).toLower());
    if (column == filterColumns().end()) {
      spec.error = CurveTable::tr("unknown column '%1' (id, length, goal, assigned, f, lo, hi)")
                       .arg(m.captured(1));
      continue;
    }
    spec.conditions.push_back({column->second, m.captured(2), m.captured(3).toDouble()});
  }
  static const QRegularExpression separators(R"([\s,]+)");
  for (const QString& word : rest.split(separators, Qt::SkipEmptyParts))
    if (word.compare("and", Qt::CaseInsensitive) != 0) spec.words << word;
  return spec;
}

/// One row per curve; values computed from the system and the intervals when asked for.
class CurveTableModel : public QAbstractTableModel {
 public:
  using QAbstractTableModel::QAbstractTableModel;

  void reset(const Model* model, const ConstraintSystem* system) {
    beginResetModel();
    rows_.clear();
    if (model && system) {
      for (const Curve& c : model->curves()) {
        Row row;
        row.id = c.id;
        row.length = c.length;
        row.goal = system->curves[c.id];
        QStringList context;
        for (Id s : c.surfaces)
          context << QString("%1 %2")
                         .arg(QString::fromStdString(schemeName(system->surfaces[s].scheme)))
                         .arg(s);
        row.context = context.join(", ");
        rows_.push_back(row);
      }
    }
    if (intervals_.size() != rows_.size()) intervals_.clear();
    endResetModel();
  }

  void setIntervals(const std::vector<long>& intervals) {
    intervals_ = intervals.size() == rows_.size() ? intervals : std::vector<long>{};
    if (!rows_.empty())
      emit dataChanged(index(0, CurveTable::Assigned),
                       index(static_cast<int>(rows_.size()) - 1, CurveTable::F));
  }

  [[nodiscard]] bool hard(int row) const {
    return rows_[static_cast<size_t>(row)].goal.firmness == Firmness::Hard;
  }
  [[nodiscard]] iastudio::Id curveAt(int row) const { return rows_[static_cast<size_t>(row)].id; }

  int rowCount(const QModelIndex& parent) const override {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
  }
  int columnCount(const QModelIndex& parent) const override {
    return parent.isValid() ? 0 : CurveTable::ColumnCount;
  }

  QVariant headerData(int section, Qt::Orientation orientation, int role) const override {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    static const char* const names[] = {"curve",    "length", "goal", "assigned", "f",
                                        "firmness", "lo",     "hi",   "surfaces"};
    return QString(names[section]);
  }

  QVariant data(const QModelIndex& index, int role) const override {
    if (!index.isValid() || (role != Qt::DisplayRole && role != kValueRole)) return {};
    const Row& row = rows_[static_cast<size_t>(index.row())];
    const bool solved = !intervals_.empty();
    const long x = solved ? intervals_[static_cast<size_t>(row.id - 1)] : 0;
    const bool display = role == Qt::DisplayRole;
    switch (index.column()) {
      case CurveTable::Id:
        return static_cast<qlonglong>(row.id);
      case CurveTable::Length:
        return display ? QVariant(QString::number(row.length, 'g', 4)) : QVariant(row.length);
      case CurveTable::Goal:
        return display ? QVariant(QString::number(row.goal.goal, 'g', 4)) : QVariant(row.goal.goal);
      case CurveTable::Assigned:
        return solved ? QVariant(static_cast<qlonglong>(x)) : QVariant();
      case CurveTable::F: {
        if (!solved) return {};
        const double f = goalRatio(row.goal.goal, x);
        return display ? QVariant(QString::number(f, 'f', 3)) : QVariant(f);
      }
      case CurveTable::Firmness:
        return QString::fromStdString(firmnessName(row.goal.firmness));
      case CurveTable::Lo:
        return static_cast<qlonglong>(row.goal.lo);
      case CurveTable::Hi:
        if (row.goal.hi) return static_cast<qlonglong>(*row.goal.hi);
        return display ? QVariant(QString("-")) : QVariant(std::numeric_limits<double>::infinity());
      case CurveTable::Context:
        return row.context;
      default:
        return {};
    }
  }

 private:
  struct Row {
    iastudio::Id id = 0;
    double length = 0;
    CurveGoal goal;
    QString context;
  };
  std::vector<Row> rows_;
  std::vector<long> intervals_;
};

/// Sorts by value, filters by the parsed conditions, words and "fixed only".
class CurveFilter : public QSortFilterProxyModel {
 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;

  void setFilter(CurveFilterSpec spec, bool fixedOnly) {
    spec_ = std::move(spec);
    fixedOnly_ = fixedOnly;
    invalidateFilter();
  }

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
    const auto* curves = static_cast<const CurveTableModel*>(sourceModel());
    if (fixedOnly_ && !curves->hard(row)) return false;
    for (const CurveFilterSpec::Condition& c : spec_.conditions) {
      const QVariant value = curves->index(row, c.column, parent).data(kValueRole);
      if (!value.isValid() || !holds(value.toDouble(), c.op, c.value)) return false;
    }
    if (spec_.words.isEmpty()) return true;
    QString text = QString("curve %1").arg(curves->curveAt(row));
    for (int column = CurveTable::Firmness; column < CurveTable::ColumnCount; ++column)
      text += " " + curves->index(row, column, parent).data(Qt::DisplayRole).toString();
    for (const QString& word : spec_.words)
      if (!text.contains(word, Qt::CaseInsensitive)) return false;
    return true;
  }

 private:
  CurveFilterSpec spec_;
  bool fixedOnly_ = false;
};

CurveTable::CurveTable(QWidget* parent)
    : QWidget(parent),
      model_(new CurveTableModel(this)),
      proxy_(new CurveFilter(this)),
      view_(new QTableView(this)),
      filter_(new QLineEdit(this)),
      fixedOnly_(new QCheckBox(tr("Fixed only"), this)),
      count_(new QLabel(this)),
      goal_(new QDoubleSpinBox(this)),
      setGoal_(new QPushButton(tr("Set goal"), this)),
      fix_(new QPushButton(tr("Fix at assigned"), this)),
      clear_(new QPushButton(tr("Clear settings"), this)) {
  proxy_->setSourceModel(model_);
  proxy_->setSortRole(kValueRole);
  view_->setModel(proxy_);
  view_->setSortingEnabled(true);
  view_->sortByColumn(Id, Qt::AscendingOrder);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 4);
  view_->horizontalHeader()->setStretchLastSection(true);
  filter_->setPlaceholderText(tr("filter: f > 1.5, goal >= 3, text (map, soft, ...)"));
  filter_->setClearButtonEnabled(true);
  filter_->setToolTip(
      tr("Conditions on columns (f > 1.5, goal >= 3, assigned = 4) and words "
         "to find, joined by commas or spaces"));
  fixedOnly_->setToolTip(tr("Only curves with a hard count"));
  goal_->setToolTip(tr("The goal Set goal gives every selected curve"));
  goal_->setRange(1, 1e6);
  goal_->setDecimals(2);
  goal_->setValue(4);
  setGoal_->setToolTip(tr("A soft goal of this many intervals on every selected curve"));
  fix_->setToolTip(tr("Fix every selected curve at its assigned count (hard)"));
  clear_->setToolTip(tr("Remove the goals, counts and bounds set on the selected curves"));

  auto* top = new QHBoxLayout;
  top->addWidget(filter_, 1);
  top->addWidget(fixedOnly_);
  top->addWidget(count_);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(new QLabel(tr("Selected curves:"), this));
  bottom->addWidget(goal_);
  bottom->addWidget(setGoal_);
  bottom->addWidget(fix_);
  bottom->addWidget(clear_);
  bottom->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(top);
  layout->addWidget(view_, 1);
  layout->addLayout(bottom);

  connect(filter_, &QLineEdit::textChanged, this, &CurveTable::applyFilter);
  connect(fixedOnly_, &QCheckBox::toggled, this, &CurveTable::applyFilter);
  connect(view_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
    updateButtons();
    if (!selecting_) emit curvesSelected(selectedCurves());
  });
  connect(setGoal_, &QPushButton::clicked, this,
          [this] { emit goalRequested(selectedCurves(), goal_->value()); });
  connect(fix_, &QPushButton::clicked, this, [this] { emit fixRequested(selectedCurves()); });
  connect(clear_, &QPushButton::clicked, this, [this] { emit clearRequested(selectedCurves()); });
  updateButtons();
}

void CurveTable::show(const Model* model, const ConstraintSystem* system,
                      const std::vector<long>& intervals) {
  const std::vector<iastudio::Id> kept = selectedCurves();
  model_->reset(model, system);
  model_->setIntervals(intervals);
  applyFilter();
  selecting_ = true;
  for (iastudio::Id c : kept) {
    const QModelIndex at = proxy_->mapFromSource(model_->index(static_cast<int>(c - 1), 0));
    if (at.isValid())
      view_->selectionModel()->select(at, QItemSelectionModel::Select | QItemSelectionModel::Rows);
  }
  selecting_ = false;
  updateButtons();
}

void CurveTable::setIntervals(const std::vector<long>& intervals) {
  model_->setIntervals(intervals);
  applyFilter();  // conditions on assigned and f see the new values
}

void CurveTable::selectCurve(std::optional<iastudio::Id> curve) {
  selectCurves(curve ? std::vector<iastudio::Id>{*curve} : std::vector<iastudio::Id>{});
}

void CurveTable::selectCurves(const std::vector<iastudio::Id>& curves) {
  selecting_ = true;
  view_->selectionModel()->clearSelection();
  QItemSelection selection;
  QModelIndex first;
  for (const iastudio::Id curve : curves) {
    if (curve < 1 || curve > model_->rowCount({})) continue;
    const QModelIndex at = proxy_->mapFromSource(model_->index(static_cast<int>(curve - 1), 0));
    if (!at.isValid()) continue;  // filtered out
    selection.select(at, at);
    if (!first.isValid()) first = at;
  }
  view_->selectionModel()->select(selection,
                                  QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  if (first.isValid()) view_->scrollTo(first);
  selecting_ = false;
  updateButtons();
}

std::vector<iastudio::Id> CurveTable::selectedCurves() const {
  std::vector<iastudio::Id> curves;
  for (const QModelIndex& row : view_->selectionModel()->selectedRows())
    curves.push_back(model_->curveAt(proxy_->mapToSource(row).row()));
  std::sort(curves.begin(), curves.end());
  return curves;
}

std::vector<iastudio::Id> CurveTable::shownCurves() const {
  std::vector<iastudio::Id> curves;
  for (int r = 0; r < proxy_->rowCount(); ++r)
    curves.push_back(model_->curveAt(proxy_->mapToSource(proxy_->index(r, 0)).row()));
  return curves;
}

void CurveTable::applyFilter() {
  CurveFilterSpec spec = parseCurveFilter(filter_->text());
  const QString error = spec.error;
  proxy_->setFilter(std::move(spec), fixedOnly_->isChecked());
  count_->setText(error.isEmpty()
                      ? tr("%1 of %2 curves").arg(proxy_->rowCount()).arg(model_->rowCount({}))
                      : error);
  count_->setStyleSheet(error.isEmpty() ? QString() : QString("color: #b00020"));
}

void CurveTable::updateButtons() {
  const bool any = view_->selectionModel()->hasSelection();
  setGoal_->setEnabled(any);
  fix_->setEnabled(any);
  clear_->setEnabled(any);
}

}  // namespace iastudio::ui
