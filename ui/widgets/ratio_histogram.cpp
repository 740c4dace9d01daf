#include "ratio_histogram.h"

#include <QFontMetrics>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <utility>

namespace iastudio::ui {

namespace {

// Colours of the two halves of a bar (ColorBrewer's RdBu ends, readable by colour-blind users)
// and of the text.
const QColor kCoarser(178, 24, 43);
const QColor kFiner(33, 102, 172);

// The title line is kTitle high; below it room for the count over the tallest bar.
constexpr int kTitle = 22, kCountRoom = 16;
constexpr int kLeft = 36, kRight = 8, kTop = kTitle + kCountRoom, kBottom = 34;

}  // namespace

RatioHistogram::RatioHistogram(QWidget* parent)
    : QWidget(parent), bins_(ratioHistogram(ConstraintSystem{}, {})) {
  setMouseTracking(true);
  setMinimumHeight(120);
  setToolTip(
      tr("Curves by their ratio f of assigned intervals to goal; click a bar to select"
         " its curves"));
}

void RatioHistogram::show(const ConstraintSystem* system, const std::vector<long>& intervals) {
  // Both branches lvalues: `system ? *system : ConstraintSystem{}` copied the whole system
  // (8 ms of opening plate-holes-1000).
  static const ConstraintSystem none;
  static const std::vector<long> noIntervals;
  bins_ = ratioHistogram(system ? *system : none, system ? intervals : noIntervals);
  total_ = 0;
  for (const RatioBin& b : bins_) total_ += static_cast<int>(b.curves.size());
  update();
}

const std::vector<Id>& RatioHistogram::binCurves(int bin) const {
  return bins_.at(static_cast<size_t>(bin)).curves;
}

int RatioHistogram::coarserIn(int bin) const { return bins_.at(static_cast<size_t>(bin)).coarser; }

QString RatioHistogram::binLabel(int bin) const {
  return QString::fromStdString(ratioBinLabel(bins_.at(static_cast<size_t>(bin))));
}

QRect RatioHistogram::plotArea() const { return rect().adjusted(kLeft, kTop, -kRight, -kBottom); }

QRect RatioHistogram::barRect(int bin) const {
  const RatioBin& b = bins_.at(static_cast<size_t>(bin));
  if (b.curves.empty()) return {};
  size_t most = 1;
  for (const RatioBin& other : bins_) most = std::max(most, other.curves.size());
  const QRect area = plotArea();
  const double slot = static_cast<double>(area.width()) / static_cast<double>(bins_.size());
  const int height =
      std::max(2, static_cast<int>(area.height() * static_cast<double>(b.curves.size()) / most));
  const int left = area.left() + static_cast<int>(slot * bin + slot * 0.12);
  const int width = std::max(3, static_cast<int>(slot * 0.76));
  return {left, area.bottom() - height + 1, width, height};
}

int RatioHistogram::binAt(QPoint p) const {
  const QRect area = plotArea();
  if (p.x() < area.left() || p.x() > area.right() || p.y() > rect().bottom()) return -1;
  const double slot = static_cast<double>(area.width()) / static_cast<double>(bins_.size());
  const int bin = static_cast<int>((p.x() - area.left()) / slot);
  return bin >= 0 && bin < binCount() ? bin : -1;
}

void RatioHistogram::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QRect area = plotArea();
  painter.setPen(palette().text().color());
  if (total_ == 0) {
    painter.drawText(rect(), Qt::AlignCenter, tr("no intervals yet"));
    return;
  }
  // The title, then the key of the two colours, each shortened (never clipped) to the width.
  const QFontMetrics metrics(font());
  const QRect line(6, 2, width() - 12, kTitle - 4);
  const QString title =
      metrics.elidedText(tr("%1 curves by f").arg(total_), Qt::ElideRight, line.width());
  painter.drawText(line, Qt::AlignLeft | Qt::AlignVCenter, title);
  int x = line.left() + metrics.horizontalAdvance(title) + 16;
  const std::pair<QColor, QString> key[] = {{kCoarser, tr("more intervals than the goal")},
                                            {kFiner, tr("as many or fewer")}};
  for (const auto& [color, text] : key) {
    const int room = line.right() - x - 14;
    if (room < 3 * metrics.averageCharWidth()) break;
    painter.fillRect(QRect(x, line.center().y() - 5, 10, 10), color);
    const QString shown = metrics.elidedText(text, Qt::ElideRight, room);
    painter.drawText(QRect(x + 14, line.top(), room, line.height()),
                     Qt::AlignLeft | Qt::AlignVCenter, shown);
    x += 14 + metrics.horizontalAdvance(shown) + 16;
  }
  painter.drawLine(area.bottomLeft(), area.bottomRight());
  const double slot = static_cast<double>(area.width()) / static_cast<double>(bins_.size());
  // Bin labels wider than their slot ("1.2-1.35" on a narrow histogram) are staggered over two
  // lines so that neighbours never run together.
  bool staggered = false;
  for (int b = 0; b < binCount(); ++b)
    staggered = staggered || metrics.horizontalAdvance(binLabel(b)) > slot - 4;
  for (int b = 0; b < binCount(); ++b) {
    const int row = staggered && b % 2 == 1 ? metrics.height() : 0;
    const QRect labelBox(area.left() + static_cast<int>(slot * (b - 0.5)), area.bottom() + 4 + row,
                         static_cast<int>(2 * slot), kBottom - 6 - row);
    painter.setPen(palette().text().color());
    painter.drawText(labelBox, Qt::AlignHCenter | Qt::AlignTop, binLabel(b));
    const QRect bar = barRect(b);
    if (bar.isEmpty()) continue;
    const RatioBin& bin = bins_[static_cast<size_t>(b)];
    const int coarserHeight = static_cast<int>(bar.height() * static_cast<double>(bin.coarser) /
                                               static_cast<double>(bin.curves.size()));
    painter.fillRect(
        QRect(bar.left(), bar.bottom() - coarserHeight + 1, bar.width(), coarserHeight), kCoarser);
    painter.fillRect(QRect(bar.left(), bar.top(), bar.width(), bar.height() - coarserHeight),
                     kFiner);
    painter.drawText(QRect(bar.left() - 10, bar.top() - 16, bar.width() + 20, 14),
                     Qt::AlignHCenter | Qt::AlignBottom, QString::number(bin.curves.size()));
  }
}

void RatioHistogram::mousePressEvent(QMouseEvent* event) {
  const int bin = binAt(event->position().toPoint());
  if (bin >= 0 && !bins_[static_cast<size_t>(bin)].curves.empty())
    emit curvesPicked(bins_[static_cast<size_t>(bin)].curves);
}

bool RatioHistogram::event(QEvent* event) {
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    const int bin = binAt(help->pos());
    if (bin >= 0 && total_ > 0) {
      const RatioBin& b = bins_[static_cast<size_t>(bin)];
      QToolTip::showText(help->globalPos(),
                         tr("f %1: %2 curves (%3 with more intervals than the goal, %4 with "
                            "fewer); click to select them")
                             .arg(binLabel(bin))
                             .arg(b.curves.size())
                             .arg(b.coarser)
                             .arg(static_cast<int>(b.curves.size()) - b.coarser),
                         this);
      return true;
    }
  }
  return QWidget::event(event);
}

}  // namespace iastudio::ui
