#include "curve_panel.h"

#include "iastudio/curve_limits.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace iastudio::ui {

CurvePanel::CurvePanel(QWidget* parent) : QWidget(parent) {
  auto* form = new QFormLayout(this);
  title_ = new QLabel(this);
  form->addRow(title_);
  goal_ = new QLabel(this);
  form->addRow(tr("goal"), goal_);
  solved_ = new QLabel(this);
  form->addRow(tr("assigned"), solved_);
  intervals_ = new QDoubleSpinBox(this);
  intervals_->setRange(0, 1e6);
  intervals_->setDecimals(2);
  intervals_->setSpecialValueText(tr("from size"));
  intervals_->setToolTip(
      tr("The goal as a count of intervals (soft unless the firmness is "
         "hard, which fixes it); empty: the goal comes from the size"));
  form->addRow(tr("intervals"), intervals_);
  size_ = new QDoubleSpinBox(this);
  size_->setRange(0, 1e9);
  size_->setDecimals(4);
  size_->setSpecialValueText(tr("inherited"));
  size_->setToolTip(
      tr("Interval size for this curve: goal = length / size; empty: the "
         "surface's, the volume's or the model's size"));
  form->addRow(tr("size"), size_);
  firmness_ = new QComboBox(this);
  firmness_->addItems({"default", "soft", "hard"});
  firmness_->setToolTip(
      tr("hard: the count is fixed; soft or default: a goal the solver "
         "comes as close to as the constraints allow"));
  form->addRow(tr("firmness"), firmness_);
  lo_ = new QSpinBox(this);
  lo_->setRange(1, 1000000);
  lo_->setToolTip(tr("The fewest intervals this curve may get"));
  form->addRow(tr("lower bound"), lo_);
  hi_ = new QSpinBox(this);
  hi_->setRange(0, 1000000);
  hi_->setSpecialValueText(tr("none"));
  hi_->setToolTip(tr("The most intervals this curve may get (none: no limit)"));
  form->addRow(tr("upper bound"), hi_);
  // Last: the list can be long, and the fields above are what the user edits.
  limits_ = new QLabel(this);
  limits_->setWordWrap(true);
  limits_->setTextFormat(Qt::RichText);
  limits_->setToolTip(
      tr("What a move of this curve alone toward its goal would break: the rows"
         " and bounds that hold it where it is"));
  form->addRow(tr("limited by"), limits_);

  for (QDoubleSpinBox* box : {intervals_, size_})
    connect(box, &QDoubleSpinBox::editingFinished, this, &CurvePanel::emitEdited);
  for (QSpinBox* box : {lo_, hi_})
    connect(box, &QSpinBox::editingFinished, this, &CurvePanel::emitEdited);
  connect(firmness_, &QComboBox::activated, this, &CurvePanel::emitEdited);
}

void CurvePanel::show(const Model& model, const ConstraintSystem& system, const Settings& settings,
                      Id curve) {
  filling_ = true;
  curve_ = curve;
  const Curve& c = model.curve(curve);
  const CurveGoal& g = system.curves[curve];
  CurveSettings user;
  if (auto it = settings.curves.find(curve); it != settings.curves.end()) user = it->second;
  title_->setText(QString("<b>%1</b> (%2, length %3)")
                      .arg(QString::fromStdString(displayName(EntityKind::Curve, curve)),
                           QString::fromStdString(c.geometry), QString::number(c.length, 'g', 5)));
  goal_->setText(QString("%1 (%2%3)")
                     .arg(QString::number(g.goal, 'g', 5),
                          QString::fromStdString(firmnessName(g.firmness)),
                          g.size > 0 ? QString(", size %1").arg(g.size, 0, 'g', 4) : QString()));
  intervals_->setValue(user.intervals.value_or(0));
  size_->setValue(user.size.value_or(0));
  firmness_->setCurrentIndex(static_cast<int>(user.firmness.value_or(g.firmness)));
  lo_->setValue(static_cast<int>(user.lo.value_or(1)));
  hi_->setValue(static_cast<int>(user.hi.value_or(0)));
  filling_ = false;
}

void CurvePanel::showIntervals(long intervals) {
  solved_->setText(tr("%1 intervals").arg(intervals));
}

void CurvePanel::showNoIntervals(const QString& why) {
  solved_->setText(why);
  limits_->clear();
}

void CurvePanel::showLimits(const CurveLimits& limits, const ConstraintSystem& system) {
  if (limits.direction == 0) {
    limits_->setText(tr("nothing: %1 is its best count (f %2)")
                         .arg(limits.assigned)
                         .arg(limits.ratio, 0, 'g', 4));
    return;
  }
  QString html = tr("f %1; %2 would be better")
                     .arg(limits.ratio, 0, 'g', 4)
                     .arg(limits.direction > 0 ? tr("more") : tr("fewer"));
  // A curve in many rows (a sweep's paths and cycles): the first few of each move, then a count.
  constexpr int kShown = 6;
  int step = 0, shown = 0, more = 0;
  auto flushMore = [&] {
    if (more > 0) html += tr("<li>and %1 more</li>").arg(more);
    more = 0;
  };
  for (const CurveLimit& l : limits.limits) {
    if (l.step != step) {
      flushMore();
      shown = 0;
      html += (step == 0 ? "" : "</ul>") +
              tr("<br>%1 would break:<ul style=\"margin:0\">").arg(limits.assigned + l.step);
      step = l.step;
    }
    if (shown++ >= kShown) {
      ++more;
      continue;
    }
    const QString what =
        l.row ? QString::fromStdString(system.row(l.row).text).toHtmlEscaped() : tr("its bound");
    html += QString("<li>%1 <i>(%2)</i></li>").arg(what, QString::fromStdString(l.why));
  }
  flushMore();
  if (step != 0) html += "</ul>";
  limits_->setText(html);
}

void CurvePanel::emitEdited() {
  if (filling_ || curve_ == 0) return;
  CurveSettings s;
  if (intervals_->value() > 0) s.intervals = intervals_->value();
  if (size_->value() > 0) s.size = size_->value();
  const auto firmness = static_cast<Firmness>(firmness_->currentIndex());
  if (firmness != Firmness::Default) s.firmness = firmness;  // a bare count is soft
  if (lo_->value() > 1) s.lo = lo_->value();
  if (hi_->value() > 0) s.hi = hi_->value();
  emit edited(curve_, s);
}

}  // namespace iastudio::ui
