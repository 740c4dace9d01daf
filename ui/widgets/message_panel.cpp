#include "message_panel.h"

#include <QTime>

#include "message_detail.h"

namespace iastudio::ui {

namespace {
constexpr int kSeverityRole = Qt::UserRole + 1;
}

MessagePanel::MessagePanel(QWidget* parent) : QListWidget(parent) {
  setWordWrap(true);
  setObjectName("messagePanel");
  setToolTip(tr("Double-click a message to select the curve, surface or volume it names"));
  connect(this, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    if (auto entity = firstNamedEntity(item->data(Qt::UserRole).toString()))
      emit entityActivated(*entity);
  });
  connect(this, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    emit messageSelected(item ? item->data(Qt::UserRole).toString() : QString());
  });
}

void MessagePanel::report(const QString& message, Severity severity) {
  auto* item = new QListWidgetItem(QTime::currentTime().toString("HH:mm:ss") + "  " + message);
  item->setData(Qt::UserRole, message);
  item->setData(kSeverityRole, static_cast<int>(severity));
  if (severity == Severity::Error) item->setForeground(QColor(170, 20, 20));
  if (severity == Severity::Warning) item->setForeground(QColor(150, 90, 0));
  insertItem(0, item);
  setCurrentItem(item);  // the detail view under the list shows the newest message
}

QString MessagePanel::latest() const {
  return count() ? item(0)->data(Qt::UserRole).toString() : QString();
}

MessagePanel::Severity MessagePanel::latestSeverity() const {
  return count() ? static_cast<Severity>(item(0)->data(kSeverityRole).toInt()) : Severity::Note;
}

std::optional<PickedEntity> firstNamedEntity(const QString& message) {
  std::vector<PickedEntity> named;
  (void)linkedEntitiesHtml(message, &named);
  if (named.empty()) return std::nullopt;
  return named.front();
}

}  // namespace iastudio::ui
