#pragma once
// The main window: the 3-D view in the centre, the model tree and the properties panel in docks,
// File/Examples/View menus. A model that fails to load is reported and the current one is kept.

#include <QMainWindow>
#include <functional>
#include <memory>
#include <optional>

#include "iastudio/topology.h"
#include "model_scene.h"

namespace iastudio::ui {

class VtkViewWidget;
class ModelTree;
class PropertiesPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads a file or "example:NAME". On failure the error is reported (a dialog by default)
  /// and the current model stays. Returns whether the model was loaded.
  bool openModel(const QString& spec);
  /// Selects an entity in the view, the tree and the properties panel.
  void select(std::optional<PickedEntity> entity);

  /// Replaces the error dialog (tests capture messages instead of showing a modal box).
  void setErrorReporter(std::function<void(const QString&)> reporter);

  [[nodiscard]] const Model* model() const { return model_.get(); }
  [[nodiscard]] std::optional<PickedEntity> selection() const { return selection_; }
  [[nodiscard]] VtkViewWidget* view() const { return view_; }
  [[nodiscard]] ModelTree* tree() const { return tree_; }
  [[nodiscard]] PropertiesPanel* properties() const { return properties_; }

 private:
  void buildMenus();
  void reportError(const QString& message);

  std::unique_ptr<Model> model_;
  std::optional<PickedEntity> selection_;
  VtkViewWidget* view_ = nullptr;
  ModelTree* tree_ = nullptr;
  PropertiesPanel* properties_ = nullptr;
  std::function<void(const QString&)> errorReporter_;
};

}  // namespace iastudio::ui
