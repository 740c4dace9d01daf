#include "save_dialog.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QRegularExpression>

namespace iastudio::ui {

QString withFilterSuffix(const QString& path, const QString& filter) {
  if (path.isEmpty() || !QFileInfo(path).suffix().isEmpty()) return path;
  static const QRegularExpression extension(R"(\*\.([A-Za-z0-9]+(?:\.[A-Za-z0-9]+)?))");
  const QRegularExpressionMatch m = extension.match(filter);
  return m.hasMatch() ? path + "." + m.captured(1) : path;
}

QString askSaveFileName(QWidget* parent, const QString& title, const QString& filters) {
  QString selected;
  const QString path = QFileDialog::getSaveFileName(parent, title, QString(), filters, &selected);
  return withFilterSuffix(path, selected.isEmpty() ? filters : selected);
}

}  // namespace iastudio::ui
