#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "model_tree.h"
#include "properties_panel.h"
#include "vtk_view_widget.h"

namespace iastudio::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("IA Studio"));
  view_ = new VtkViewWidget(this);
  setCentralWidget(view_);

  tree_ = new ModelTree(this);
  auto* treeDock = new QDockWidget(tr("Model"), this);
  treeDock->setObjectName("modelDock");
  treeDock->setWidget(tree_);
  addDockWidget(Qt::LeftDockWidgetArea, treeDock);

  properties_ = new PropertiesPanel(this);
  auto* propertiesDock = new QDockWidget(tr("Properties"), this);
  propertiesDock->setObjectName("propertiesDock");
  propertiesDock->setWidget(properties_);
  addDockWidget(Qt::RightDockWidgetArea, propertiesDock);

  connect(view_, &VtkViewWidget::entityClicked, this,
          [this](std::optional<PickedEntity> entity) { select(entity); });
  connect(tree_, &ModelTree::entitySelected, this,
          [this](std::optional<PickedEntity> entity) { select(entity); });
  buildMenus();
  statusBar()->showMessage(tr("Open a model (File > Open) or pick one from Examples."));
  resize(1200, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open model"), QString(),
        tr("CAD models (*.step *.stp *.step.gz *.stp.gz *.brep *.brp);;All files (*)"));
    if (!path.isEmpty()) openModel(path);
  });
  open->setShortcut(QKeySequence::Open);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
  quit->setShortcut(QKeySequence::Quit);

  QMenu* examples = menuBar()->addMenu(tr("&Examples"));
  for (const ExampleInfo& info : listExamples()) {
    QString name = QString::fromStdString(info.name);
    if (name == "plate-holes-N") name = "plate-holes-16";
    QAction* action =
        examples->addAction(name, this, [this, name] { openModel("example:" + name); });
    action->setToolTip(QString::fromStdString(info.description));
    action->setStatusTip(QString::fromStdString(info.description));
  }

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  const std::pair<const char*, CameraView> views[] = {{"&Iso", CameraView::Iso},
                                                      {"&Top", CameraView::Top},
                                                      {"&Front", CameraView::Front},
                                                      {"&Right", CameraView::Right}};
  for (const auto& [label, cameraView] : views) {
    const CameraView v = cameraView;
    viewMenu->addAction(tr(label), this, [this, v] { view_->setCameraView(v); });
  }
  viewMenu->addSeparator();
  viewMenu->addAction(tr("Clear selection"), this, [this] { select(std::nullopt); });
}

bool MainWindow::openModel(const QString& spec) {
  std::unique_ptr<Model> loaded;
  {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
      loaded = std::make_unique<Model>(loadModel(spec.toStdString()));
    } catch (const std::exception& e) {
      QApplication::restoreOverrideCursor();
      reportError(QString::fromStdString(e.what()));
      return false;
    }
    QApplication::restoreOverrideCursor();
  }
  model_ = std::move(loaded);
  selection_.reset();
  view_->setModel(*model_);
  tree_->setModel(model_.get());
  properties_->show(nullptr, std::nullopt);
  setWindowTitle(tr("IA Studio - %1").arg(spec));
  statusBar()->showMessage(tr("%1: %2 volumes, %3 surfaces, %4 curves, %5 vertices")
                               .arg(spec)
                               .arg(model_->volumes().size())
                               .arg(model_->surfaces().size())
                               .arg(model_->curves().size())
                               .arg(model_->vertices().size()));
  return true;
}

void MainWindow::select(std::optional<PickedEntity> entity) {
  if (!model_) return;
  selection_ = entity;
  const bool drawable =
      entity && (entity->kind == EntityKind::Surface || entity->kind == EntityKind::Curve);
  view_->setHighlight(drawable ? entity : std::nullopt);
  tree_->selectEntity(entity);
  properties_->show(model_.get(), entity);
}

void MainWindow::setErrorReporter(std::function<void(const QString&)> reporter) {
  errorReporter_ = std::move(reporter);
}

void MainWindow::reportError(const QString& message) {
  statusBar()->showMessage(message);
  if (errorReporter_) {
    errorReporter_(message);
    return;
  }
  QMessageBox::critical(this, tr("IA Studio"), message);
}

}  // namespace iastudio::ui
