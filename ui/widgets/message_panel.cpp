#include "message_panel.h"

#include <QTime>

namespace iastudio::ui {

MessagePanel::MessagePanel(QWidget* parent) : QListWidget(parent) {
  setWordWrap(true);
  setObjectName("messagePanel");
}

void MessagePanel::report(const QString& message) {
  auto* item = new QListWidgetItem(QTime::currentTime().toString("HH:mm:ss") + "  " + message);
  item->setData(Qt::UserRole, message);
  item->setForeground(QColor(170, 20, 20));
  insertItem(0, item);
}

QString MessagePanel::latest() const {
  return count() ? item(0)->data(Qt::UserRole).toString() : QString();
}

}  // namespace iastudio::ui
