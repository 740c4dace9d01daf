#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSaveFile>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>

#include "constraints_panel.h"
#include "curve_panel.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "message_panel.h"
#include "model_session.h"
#include "model_tree.h"
#include "properties_panel.h"
#include "surface_overlay.h"
#include "surface_panel.h"
#include "sweep_overlay.h"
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

  connect(
      view_, &VtkViewWidget::entityClicked, this,
      [this](std::optional<PickedEntity> entity, Qt::KeyboardModifiers modifiers) {
        if (designate_ && designate_->isChecked() && entity && entity->kind == EntityKind::Surface)
          toggleSweepRole(entity->id, modifiers & Qt::ControlModifier);
        select(entity);
      });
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
  constraints_ = new ConstraintsPanel(this);
  auto* constraintsDock = new QDockWidget(tr("Constraints"), this);
  constraintsDock->setObjectName("constraintsDock");
  constraintsDock->setWidget(constraints_);
  addDockWidget(Qt::BottomDockWidgetArea, constraintsDock);
  tabifyDockWidget(messagesDock, constraintsDock);
  constraintsDock->raise();
  connect(constraints_, &ConstraintsPanel::rowCurvesSelected, this,
          [this](std::vector<Id> curves) { view_->setEmphasizedCurves(curves); });
  resizeDocks({dock}, {400}, Qt::Horizontal);
  resizeDocks({messagesDock}, {150}, Qt::Vertical);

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

bool MainWindow::loadSettings(const QString& path) {
  if (!session_) return false;
  try {
    return applySettings(readSettingsFile(path.toStdString()));
  } catch (const std::exception& e) {
    messages_->report(QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::saveSettings(const QString& path) {
  if (!session_) return false;
  // QSaveFile writes a temporary file and renames it: an old file is never left half written.
  QSaveFile out(path);
  const QByteArray json = QByteArray::fromStdString(settingsToJson(session_->settings()) + "\n");
  if (!out.open(QIODevice::WriteOnly) || out.write(json) != json.size() || !out.commit()) {
    messages_->report(tr("%1: cannot write the settings (%2)").arg(path, out.errorString()));
    return false;
  }
  statusBar()->showMessage(tr("settings saved to %1").arg(path));
  return true;
}

void MainWindow::sweepAll(std::optional<Vec3> direction) {
  if (!session_) return;
  Settings s = session_->settings();
  for (const Volume& v : session_->model().volumes()) {
    SweepSettings w;
    w.direction = direction;
    w.automatic = !direction;
    s.sweeps[v.id] = w;
  }
  draft_.clear();
  applySettings(s);
}

void MainWindow::setDesignating(bool on) {
  if (designate_ && designate_->isChecked() != on) designate_->setChecked(on);
  if (!on || !session_) return;
  // Start from what the engine designated (by direction or automatically), as explicit ids.
  draft_.clear();
  for (const VolumeSweep& sweep : session_->system().sweeps)
    draft_[sweep.spec.volume] = {sweep.spec.sources, sweep.spec.targets, std::nullopt, false};
  statusBar()->showMessage(
      tr("Designating sweeps: click a surface for a source, Ctrl+click for a target"));
}

void MainWindow::toggleSweepRole(Id surface, bool target) {
  if (!session_) return;
  const Id volume = session_->model().surface(surface).volume;
  SweepSettings& w = draft_[volume];
  auto toggle = [surface](std::vector<Id>& list) {
    auto it = std::find(list.begin(), list.end(), surface);
    if (it == list.end())
      list.push_back(surface);
    else
      list.erase(it);
  };
  auto remove = [surface](std::vector<Id>& list) {
    list.erase(std::remove(list.begin(), list.end(), surface), list.end());
  };
  toggle(target ? w.targets : w.sources);
  remove(target ? w.sources : w.targets);
  Settings s = session_->settings();
  s.sweeps[volume] = w;
  if (w.sources.empty() || w.targets.empty()) {
    statusBar()->showMessage(tr("volume %1: pick %2")
                                 .arg(volume)
                                 .arg(w.sources.empty() ? tr("a source") : tr("a target")));
    refreshModelViews();
    return;
  }
  if (auto refusal = session_->apply(s)) {
    messages_->report(*refusal);
    statusBar()->showMessage(*refusal);
    refreshModelViews();
  }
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
  file->addAction(tr("Load settings..."), this, [this] {
    if (!session_) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Load settings"), QString(),
                                                      tr("Settings (*.json);;All files (*)"));
    if (!path.isEmpty()) loadSettings(path);
  });
  file->addAction(tr("Save settings..."), this, [this] {
    if (!session_) return;
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save settings"), QString(), tr("Settings (*.json)"));
    if (!path.isEmpty()) saveSettings(path);
  });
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

  QMenu* sweep = menuBar()->addMenu(tr("&Sweep"));
  sweep->addAction(tr("Sweep along -z"), this, [this] { sweepAll(Vec3{0, 0, -1}); });
  sweep->addAction(tr("Sweep along direction..."), this, [this] {
    bool ok = false;
    const QString text = QInputDialog::getText(this, tr("Sweep direction"), tr("x, y, z"),
                                               QLineEdit::Normal, "0, 0, -1", &ok);
    if (!ok) return;
    const QStringList parts = text.split(',');
    if (parts.size() != 3) {
      messages_->report(tr("sweep direction '%1': expected x, y, z").arg(text));
      return;
    }
    sweepAll(Vec3{parts[0].toDouble(), parts[1].toDouble(), parts[2].toDouble()});
  });
  sweep->addAction(tr("Automatic sweep"), this, [this] { sweepAll(std::nullopt); });
  designate_ = sweep->addAction(tr("Designate by picking (click: source, Ctrl+click: target)"));
  designate_->setCheckable(true);
  connect(designate_, &QAction::toggled, this, &MainWindow::setDesignating);
  sweep->addAction(tr("Clear sweeps"), this, [this] {
    if (!session_) return;
    Settings s = session_->settings();
    s.sweeps.clear();
    draft_.clear();
    applySettings(s);
  });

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
  connect(session_.get(), &ModelSession::changed, this, [this] {
    refreshModelViews();
    refreshSelection();
  });
  draft_.clear();
  const Model& model = session_->model();
  selection_.reset();
  view_->setModel(model);
  tree_->setModel(&model);
  // A built-in example comes with its intended sweep; other models start without one.
  const auto intended = intendedSweep(model);
  if (!intended.empty()) {
    Settings s = session_->settings();
    for (const SweepDesignation& d : intended)
      s.sweeps[d.volume] = {d.sources, d.targets, std::nullopt, false};
    if (auto refusal = session_->apply(s)) messages_->report(*refusal);
  }
  refreshModelViews();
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

void MainWindow::refreshModelViews() {
  if (!session_) return;
  const ConstraintSystem& system = session_->system();
  // The engine's sweeps, or (while designating) the draft's picks in source/target colours.
  SweepOverlay overlay = makeSweepOverlay(session_->model(), system.sweeps);
  bool draftPending = false;
  for (const auto& [volume, w] : draft_) {
    bool applied = false;
    for (const VolumeSweep& sweep : system.sweeps)
      applied = applied || (sweep.spec.volume == volume && sweep.spec.sources == w.sources &&
                            sweep.spec.targets == w.targets);
    if (applied) continue;
    draftPending = true;
    for (Id s : w.sources) overlay.surfaceColors[s] = sourceColor();
    for (Id t : w.targets) overlay.surfaceColors[t] = targetColor();
  }
  if (system.sweeps.empty() && !draftPending)
    view_->setSweepOverlay(nullptr);
  else
    view_->setSweepOverlay(&overlay);
  constraints_->show(&system);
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
