#pragma once
// The GUI's error panel: every refused edit and failed load, newest first, with the entity the
// engine named. Non-modal, so an engineer keeps working while reading it.

#include <QListWidget>

namespace iastudio::ui {

class MessagePanel : public QListWidget {
  Q_OBJECT

 public:
  explicit MessagePanel(QWidget* parent = nullptr);
  void report(const QString& message);
  [[nodiscard]] QString latest() const;
};

}  // namespace iastudio::ui
