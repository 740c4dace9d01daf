#include "edit_names.h"

#include <QStringList>
#include <optional>

namespace iastudio::ui {

namespace {

QString number(double v) { return QString::number(v, 'g', 5); }

template <class T, class F>
void change(QStringList& out, const char* what, const std::optional<T>& a,
            const std::optional<T>& b, const QString& unset, F text) {
  if (a == b) return;
  out << QString("%1 %2 -> %3").arg(what, a ? text(*a) : unset, b ? text(*b) : unset);
}

}  // namespace

QString curveEditName(Id curve, const CurveSettings& before, const CurveSettings& after,
                      double goal) {
  QStringList changes;
  change(changes, "goal", before.intervals, after.intervals, number(goal), number);
  change(changes, "size", before.size, after.size, QString("inherited"), number);
  change(changes, "firmness", before.firmness, after.firmness, QString("default"),
         [](Firmness f) { return QString::fromStdString(firmnessName(f)); });
  change(changes, "lower bound", before.lo, after.lo, QString("1"),
         [](long v) { return QString::number(v); });
  change(changes, "upper bound", before.hi, after.hi, QString("none"),
         [](long v) { return QString::number(v); });
  if (changes.isEmpty()) return QString("Edit curve %1").arg(curve);
  return QString("curve %1 %2").arg(curve).arg(changes.join(", "));
}

QString changeName(const QString& what, const QString& before, const QString& after) {
  return QString("%1 %2 -> %3").arg(what, before, after);
}

QString sizeText(const std::optional<double>& size, const QString& unset) {
  return size ? number(*size) : unset;
}

}  // namespace iastudio::ui
