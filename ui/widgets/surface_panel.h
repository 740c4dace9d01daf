#pragma once
// The selected surface: its scheme, loop minimum and vertex types (all changeable) and its
// constraint rows, all as the engine computed them.

#include <QWidget>
#include <optional>

#include "iastudio/constraint_system.h"

class QComboBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace iastudio::ui {

class SurfacePanel : public QWidget {
  Q_OBJECT

 public:
  explicit SurfacePanel(QWidget* parent = nullptr);
  /// Shows a surface of the system (the settings say which choices are the user's).
  void show(const Model& model, const ConstraintSystem& system, const Settings& settings,
            Id surface);

  [[nodiscard]] QComboBox* schemeBox() const { return scheme_; }
  [[nodiscard]] QSpinBox* loopMinimumBox() const { return loopMin_; }
  [[nodiscard]] QTableWidget* vertexTable() const { return vertices_; }
  [[nodiscard]] QTableWidget* constraintTable() const { return rows_; }
  [[nodiscard]] QLabel* sweepRole() const { return role_; }

 signals:
  /// nullopt: back to the automatic choice.
  void schemeChosen(iastudio::Id surface, std::optional<iastudio::Scheme> scheme);
  void vertexTypeChosen(iastudio::Id surface, iastudio::Id vertex,
                        std::optional<iastudio::VertexType> type);
  /// nullopt: no minimum.
  void loopMinimumChosen(iastudio::Id surface, std::optional<long> minimum);

 private:
  Id surface_ = 0;
  bool filling_ = false;
  QLabel* title_;
  QComboBox* scheme_;
  QSpinBox* loopMin_;
  int shownLoopMin_ = 0;
  QLabel* reason_;
  QLabel* role_;
  QTableWidget* vertices_;
  QTableWidget* rows_;
};

}  // namespace iastudio::ui
