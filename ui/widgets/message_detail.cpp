#include "message_detail.h"

#include <QRegularExpression>
#include <QUrl>

namespace iastudio::ui {

namespace {

const QRegularExpression& entityPattern() {
  static const QRegularExpression named(R"(\b(curve|surface|volume) (\d+)\b)");
  return named;
}

EntityKind kindNamed(const QString& kind) {
  return kind == "curve" ? EntityKind::Curve
                         : (kind == "surface" ? EntityKind::Surface : EntityKind::Volume);
}

}  // namespace

MessageDetail::MessageDetail(QWidget* parent) : QTextBrowser(parent) {
  setObjectName("messageDetail");
  setOpenLinks(false);  // a link selects its entity; nothing is navigated to
  setToolTip(tr("Click a curve, surface or volume to select it"));
  setPlaceholderText(tr("Select a message to read it here with its entities as links"));
  connect(this, &QTextBrowser::anchorClicked, this, [this](const QUrl& link) {
    if (auto entity = entityOfLink(link)) emit entityActivated(*entity);
  });
}

void MessageDetail::showMessage(const QString& message) {
  links_.clear();
  setHtml(message.isEmpty() ? QString() : linkedEntitiesHtml(message, &links_));
}

QString linkedEntitiesHtml(const QString& message, std::vector<PickedEntity>* linked) {
  QString html;
  qsizetype done = 0;
  QRegularExpressionMatchIterator it = entityPattern().globalMatch(message);
  while (it.hasNext()) {
    const QRegularExpressionMatch m = it.next();
    html += message.mid(done, m.capturedStart() - done).toHtmlEscaped();
    done = m.capturedEnd();
    bool ok = false;
    const int id = m.captured(2).toInt(&ok);
    if (!ok || id < 1) {  // no such entity can exist: plain text
      html += m.captured(0).toHtmlEscaped();
      continue;
    }
    html +=
        QString("<a href=\"entity:%1/%2\">%3</a>").arg(m.captured(1)).arg(id).arg(m.captured(0));
    if (linked) linked->push_back({kindNamed(m.captured(1)), static_cast<Id>(id)});
  }
  html += message.mid(done).toHtmlEscaped();
  html.replace('\n', "<br>");
  return html;
}

std::optional<PickedEntity> entityOfLink(const QUrl& link) {
  if (link.scheme() != "entity") return std::nullopt;
  static const QRegularExpression path(R"(^(curve|surface|volume)/(\d+)$)");
  const QRegularExpressionMatch m = path.match(link.path());
  if (!m.hasMatch()) return std::nullopt;
  bool ok = false;
  const int id = m.captured(2).toInt(&ok);
  if (!ok || id < 1) return std::nullopt;
  return PickedEntity{kindNamed(m.captured(1)), static_cast<Id>(id)};
}

}  // namespace iastudio::ui
