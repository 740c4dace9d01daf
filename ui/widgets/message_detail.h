#pragma once
// The full text of the message selected in the Messages panel, under the list: every "curve N",
// "surface N" and "volume N" in it is a link that selects that entity, so each curve and row of
// an infeasibility explanation can be visited from the text that names it.

#include <QTextBrowser>
#include <optional>

#include "picked_entity.h"

class QUrl;

namespace iastudio::ui {

class MessageDetail : public QTextBrowser {
  Q_OBJECT

 public:
  explicit MessageDetail(QWidget* parent = nullptr);
  /// Shows `message` (plain text, one line or many) with its entities as links.
  void showMessage(const QString& message);
  /// The entities the shown message links, in the order they appear (repeats kept).
  [[nodiscard]] const std::vector<PickedEntity>& links() const { return links_; }

 signals:
  /// An entity's link was clicked.
  void entityActivated(iastudio::ui::PickedEntity entity);

 private:
  std::vector<PickedEntity> links_;
};

/// `message` as HTML, escaped, line breaks kept, each "curve N", "surface N" and "volume N" an
/// anchor with href "entity:curve/N" (and so on); `linked` receives the entities in order.
[[nodiscard]] QString linkedEntitiesHtml(const QString& message, std::vector<PickedEntity>* linked);

/// The entity an "entity:KIND/N" link names; none for any other link.
[[nodiscard]] std::optional<PickedEntity> entityOfLink(const QUrl& link);

}  // namespace iastudio::ui
