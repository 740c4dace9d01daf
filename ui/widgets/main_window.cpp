#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>

#include "curve_panel.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "message_panel.h"
#include "model_session.h"
#include "model_tree.h"
#include "properties_panel.h"
#include "surface_overlay.h"
#include "surface_panel.h"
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

  buildInspector();

  connect(view_, &VtkViewWidget::entityClicked, this,
          [this](std::optional<PickedEntity> entity) { select(entity); });
  connect(tree_, &ModelTree::entitySelected, this,
          [this](std::optional<PickedEntity> entity) { select(entity); });
  buildMenus();
  statusBar()->showMessage(tr("Open a model (File > Open) or pick one from Examples."));
  resize(1200, 800);
}

MainWindow::~MainWindow() = default;

const Model* MainWindow::model() const { return session_ ? &session_->model() : nullptr; }

void MainWindow::buildInspector() {
  auto* splitter = new QSplitter(Qt::Vertical, this);
  properties_ = new PropertiesPanel(splitter);
  editors_ = new QStackedWidget(splitter);
  editors_->addWidget(new QWidget(editors_));
  surfacePanel_ = new SurfacePanel(editors_);
  curvePanel_ = new CurvePanel(editors_);
  editors_->addWidget(surfacePanel_);
  editors_->addWidget(curvePanel_);
  splitter->addWidget(properties_);
  splitter->addWidget(editors_);
  splitter->setStretchFactor(1, 2);
  auto* dock = new QDockWidget(tr("Properties"), this);
  dock->setObjectName("propertiesDock");
  dock->setWidget(splitter);
  addDockWidget(Qt::RightDockWidgetArea, dock);

  messages_ = new MessagePanel(this);
  auto* messagesDock = new QDockWidget(tr("Messages"), this);
  messagesDock->setObjectName("messagesDock");
  messagesDock->setWidget(messages_);
  addDockWidget(Qt::BottomDockWidgetArea, messagesDock);
  resizeDocks({dock}, {400}, Qt::Horizontal);
  resizeDocks({messagesDock}, {90}, Qt::Vertical);

  connect(surfacePanel_, &SurfacePanel::schemeChosen, this,
          [this](Id surface, std::optional<Scheme> scheme) {
            Settings s = session_->settings();
            s.surfaces[surface].scheme = scheme;
            applySettings(s);
          });
  connect(surfacePanel_, &SurfacePanel::vertexTypeChosen, this,
          [this](Id surface, Id vertex, std::optional<VertexType> type) {
            Settings s = session_->settings();
            if (type)
              s.surfaces[surface].vertexTypes[vertex] = *type;
            else
              s.surfaces[surface].vertexTypes.erase(vertex);
            applySettings(s);
          });
  connect(curvePanel_, &CurvePanel::edited, this, [this](Id curve, CurveSettings edited) {
    Settings s = session_->settings();
    s.curves[curve] = edited;
    applySettings(s);
  });
}

bool MainWindow::applySettings(const Settings& settings) {
  if (!session_) return false;
  if (auto refusal = session_->apply(settings)) {
    messages_->report(*refusal);
    statusBar()->showMessage(*refusal);
    refreshSelection();  // the panels show the settings that stayed
    return false;
  }
  return true;
}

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
  std::unique_ptr<ModelSession> loaded;
  {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
      loaded = std::make_unique<ModelSession>(loadModel(spec.toStdString()));
    } catch (const std::exception& e) {
      QApplication::restoreOverrideCursor();
      reportError(QString::fromStdString(e.what()));
      return false;
    }
    QApplication::restoreOverrideCursor();
  }
  session_ = std::move(loaded);
  connect(session_.get(), &ModelSession::changed, this, &MainWindow::refreshSelection);
  const Model& model = session_->model();
  selection_.reset();
  view_->setModel(model);
  tree_->setModel(&model);
  refreshSelection();
  setWindowTitle(tr("IA Studio - %1").arg(spec));
  statusBar()->showMessage(tr("%1: %2 volumes, %3 surfaces, %4 curves, %5 vertices")
                               .arg(spec)
                               .arg(model.volumes().size())
                               .arg(model.surfaces().size())
                               .arg(model.curves().size())
                               .arg(model.vertices().size()));
  return true;
}

void MainWindow::select(std::optional<PickedEntity> entity) {
  if (!session_) return;
  selection_ = entity;
  tree_->selectEntity(entity);
  refreshSelection();
}

void MainWindow::refreshSelection() {
  if (!session_) {
    properties_->show(nullptr, std::nullopt);
    editors_->setCurrentIndex(0);
    return;
  }
  const Model& model = session_->model();
  const std::optional<PickedEntity>& entity = selection_;
  const bool drawable =
      entity && (entity->kind == EntityKind::Surface || entity->kind == EntityKind::Curve);
  view_->setHighlight(drawable ? entity : std::nullopt);
  properties_->show(&model, entity);
  if (entity && entity->kind == EntityKind::Surface) {
    const SurfaceAnalysis& a = session_->system().surfaces.at(static_cast<size_t>(entity->id - 1));
    const SurfaceOverlay overlay = makeSurfaceOverlay(model, a);
    view_->setSurfaceOverlay(&overlay);
    surfacePanel_->show(model, session_->system(), session_->settings(), entity->id);
    editors_->setCurrentWidget(surfacePanel_);
  } else if (entity && entity->kind == EntityKind::Curve) {
    view_->setSurfaceOverlay(nullptr);
    curvePanel_->show(model, session_->system(), session_->settings(), entity->id);
    editors_->setCurrentWidget(curvePanel_);
  } else {
    view_->setSurfaceOverlay(nullptr);
    editors_->setCurrentIndex(0);
  }
}

void MainWindow::setErrorReporter(std::function<void(const QString&)> reporter) {
  errorReporter_ = std::move(reporter);
}

void MainWindow::reportError(const QString& message) {
  statusBar()->showMessage(message);
  messages_->report(message);
  if (errorReporter_) {
    errorReporter_(message);
    return;
  }
  QMessageBox::critical(this, tr("IA Studio"), message);
}

}  // namespace iastudio::ui
