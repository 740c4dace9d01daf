#include "main_window.h"

#include <QAction>
#include <QDockWidget>
#include <QLineEdit>
#include <QMessageBox>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>
#include <QUndoView>

#include "constraints_panel.h"
#include "curve_panel.h"
#include "curve_table.h"
#include "edit_names.h"
#include "field_undo_router.h"
#include "iastudio/by_id.h"
#include "iastudio/curve_limits.h"
#include "iastudio/model_io.h"
#include "iastudio/project.h"
#include "message_detail.h"
#include "message_panel.h"
#include "model_session.h"
#include "model_tree.h"
#include "properties_panel.h"
#include "ratio_histogram.h"
#include "solve_indicator.h"
#include "solve_runner.h"
#include "surface_overlay.h"
#include "surface_panel.h"
#include "sweep_overlay.h"
#include "vtk_view_widget.h"

namespace iastudio::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("IA Studio"));
  new FieldUndoRouter(this);  // Ctrl+Z in a field with nothing typed is the window's Undo
  view_ = new VtkViewWidget(this);
  setCentralWidget(view_);

  tree_ = new ModelTree(this);
  auto* treeDock = new QDockWidget(tr("Model"), this);
  treeDock->setObjectName("modelDock");
  treeDock->setWidget(tree_);
  addDockWidget(Qt::LeftDockWidgetArea, treeDock);

  buildInspector();
  solver_ = new SolveRunner(this);
  connect(solver_, &SolveRunner::solved, this, &MainWindow::showSolution);
  // A solve that runs past 0.2 s (the solve indicator's delay: quick ones do not flicker) greys
  // the intervals on screen, which no longer answer the settings.
  staleTimer_ = new QTimer(this);
  staleTimer_->setSingleShot(true);
  staleTimer_->setInterval(200);
  connect(solver_, &SolveRunner::started, staleTimer_, qOverload<>(&QTimer::start));
  connect(staleTimer_, &QTimer::timeout, this, [this] {
    if (solver_->busy() && session_ && lastGood_.size() == session_->model().curves().size())
      view_->setIntervals(&lastGood_, true);
  });
  solveIndicator_ = new SolveIndicator(solver_, this);
  statusBar()->addPermanentWidget(solveIndicator_);
  connect(solveIndicator_, &SolveIndicator::continueRequested, this, [this](double limit) {
    if (!session_) return;
    solver_->setTimeLimit(limit);
    solver_->request(session_->sharedModel(), session_->sharedSystem());
  });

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

MainWindow::~MainWindow() {
  // QWidget's destructor moves the focus out of a field, whose editingFinished would then edit
  // through members already gone (a window destroyed with the focus in a panel's field hung).
  for (QObject* child : findChildren<QObject*>()) child->blockSignals(true);
}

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
  messageDetail_ = new MessageDetail(this);
  auto selectNamed = [this](PickedEntity entity) {
    if (!session_) return;
    const Model& m = session_->model();
    const size_t count = entity.kind == EntityKind::Curve     ? m.curves().size()
                         : entity.kind == EntityKind::Surface ? m.surfaces().size()
                                                              : m.volumes().size();
    if (entity.id >= 1 && static_cast<size_t>(entity.id) <= count) select(entity);
  };
  connect(messages_, &MessagePanel::entityActivated, this, selectNamed);
  connect(messageDetail_, &MessageDetail::entityActivated, this, selectNamed);
  connect(messages_, &MessagePanel::messageSelected, messageDetail_, &MessageDetail::showMessage);
  auto* messageSplit = new QSplitter(Qt::Vertical, this);
  messageSplit->addWidget(messages_);
  messageSplit->addWidget(messageDetail_);
  messageSplit->setStretchFactor(0, 1);
  messageSplit->setStretchFactor(1, 1);
  // The bottom panels, tabbed together (the Constraints tab in front).
  auto bottomDock = [this](const QString& title, const char* name, QWidget* panel,
                           QDockWidget* tabWith) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(panel);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    if (tabWith) tabifyDockWidget(tabWith, dock);
    return dock;
  };
  QDockWidget* messagesDock = bottomDock(tr("Messages"), "messagesDock", messageSplit, nullptr);
  messagesDock_ = messagesDock;
  constraints_ = new ConstraintsPanel(this);
  QDockWidget* constraintsDock =
      bottomDock(tr("Constraints"), "constraintsDock", constraints_, messagesDock);
  connect(constraints_, &ConstraintsPanel::rowCurvesSelected, this, [this](std::vector<Id> curves) {
    emphasized_ = curves;
    view_->setEmphasizedCurves(curves);
  });
  curves_ = new CurveTable(this);
  bottomDock(tr("Curves"), "curvesDock", curves_, constraintsDock);
  connectCurveTable();
  histogram_ = new RatioHistogram(this);
  bottomDock(tr("Quality"), "qualityDock", histogram_, constraintsDock);
  connectHistogram();
  history_ = new QUndoView(this);
  history_->setEmptyLabel(tr("<opened>"));
  bottomDock(tr("History"), "historyDock", history_, constraintsDock);
  constraintsDock->raise();

  // Autosave: unsaved edits survive a crash; the next start offers them back.
  const int every = qEnvironmentVariableIntValue("IASTUDIO_AUTOSAVE_MS");
  autosaveTimer_ = new QTimer(this);
  connect(autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosaveNow);
  autosaveTimer_->start(every > 0 ? every : 30000);
  resizeDocks({dock}, {400}, Qt::Horizontal);
  resizeDocks({messagesDock}, {210}, Qt::Vertical);  // room for several table rows

  connect(surfacePanel_, &SurfacePanel::schemeChosen, this,
          [this](Id surface, std::optional<Scheme> scheme) {
            Settings s = session_->settings();
            auto name = [this](const std::optional<Scheme>& x) {
              return x ? QString::fromStdString(schemeName(*x)) : tr("automatic");
            };
            const QString before = name(s.surfaces[surface].scheme);
            s.surfaces[surface].scheme = scheme;
            applySettings(changeName(tr("surface %1 scheme").arg(surface), before, name(scheme)),
                          s);
          });
  connect(surfacePanel_, &SurfacePanel::loopMinimumChosen, this,
          [this](Id surface, std::optional<long> minimum) {
            Settings s = session_->settings();
            auto text = [this](const std::optional<long>& m) {
              return m ? QString::number(*m) : tr("none");
            };
            const QString before = text(s.surfaces[surface].loopMin);
            s.surfaces[surface].loopMin = minimum;
            applySettings(
                changeName(tr("surface %1 loop minimum").arg(surface), before, text(minimum)), s);
          });
  connect(constraints_, &ConstraintsPanel::userConstraintAdded, this, [this](const QString& text) {
    Settings s = session_->settings();
    s.constraints.push_back(text.toStdString());
    if (applySettings(tr("Add user constraint '%1'").arg(text), s))
      constraints_->newConstraint()->clear();
  });
  connect(constraints_, &ConstraintsPanel::userConstraintRemoved, this, [this](int number) {
    Settings s = session_->settings();
    if (number < 1 || number > static_cast<int>(s.constraints.size())) return;
    const QString text = QString::fromStdString(s.constraints[static_cast<size_t>(number - 1)]);
    s.constraints.erase(s.constraints.begin() + (number - 1));
    applySettings(tr("Remove user constraint %1 '%2'").arg(number).arg(text), s);
  });
  connect(surfacePanel_, &SurfacePanel::vertexTypeChosen, this,
          [this](Id surface, Id vertex, std::optional<VertexType> type) {
            Settings s = session_->settings();
            auto name = [this](const std::optional<VertexType>& t) {
              return t ? QString::fromStdString(vertexTypeName(*t)) : tr("automatic");
            };
            auto& types = s.surfaces[surface].vertexTypes;
            const auto was = types.find(vertex);
            const QString before =
                name(was == types.end() ? std::nullopt : std::optional<VertexType>(was->second));
            if (type)
              types[vertex] = *type;
            else
              types.erase(vertex);
            applySettings(changeName(tr("surface %1 vertex %2 type").arg(surface).arg(vertex),
                                     before, name(type)),
                          s);
          });
  connect(curvePanel_, &CurvePanel::edited, this, [this](Id curve, CurveSettings edited) {
    Settings s = session_->settings();
    const CurveSettings before = s.curves[curve];
    s.curves[curve] = edited;
    applySettings(curveEditName(curve, before, edited, session_->system().curves[curve].goal), s);
  });
}

void MainWindow::showCurveColors() {
  curveRatios_ = colorByRatio_->isChecked() && session_ && solution_
                     ? curveRatios(session_->system(), solution_->result.x)
                     : std::vector<double>{};
  view_->setCurveRatios(curveRatios_.empty() ? nullptr : &curveRatios_);
}

void MainWindow::showSolution(const ModelSolution& solution) {
  if (!session_) return;
  solution_ = std::make_unique<ModelSolution>(solution);
  const SolveResult& r = solution.result;
  const QString time = QString::number(r.seconds * 1000, 'f', 1);
  curves_->setIntervals(r.x);
  histogram_->show(&session_->system(), r.x);
  staleTimer_->stop();
  if (r.x.empty()) {
    // The last good intervals stay on screen, grey; none before on this model: none drawn.
    const bool keep = lastGood_.size() == session_->model().curves().size();
    view_->setIntervals(keep ? &lastGood_ : nullptr, true);
    showCurveColors();  // no counts, no colours
    view_->setEmphasizedCurves(solution.conflictCurves);
    const QString message =
        tr("no intervals: %1 (%2 ms)").arg(QString::fromStdString(solveStatusName(r.status)), time);
    statusBar()->showMessage(keep ? message + tr("; the last intervals found are shown in grey")
                                  : message);
    messages_->report(message + (r.explanation.empty()
                                     ? QString()
                                     : ":\n" + QString::fromStdString(r.explanation).trimmed()));
    // Why there are no intervals is the first thing to read.
    messagesDock_->raise();
  } else {
    lastGood_ = r.x;
    view_->setIntervals(&r.x);
    view_->setEmphasizedCurves(emphasized_);
    showCurveColors();
    const QString reused = r.componentsReused == 0
                               ? QString()
                               : tr("; %1 of %2 parts unchanged, not solved again")
                                     .arg(r.componentsReused)
                                     .arg(r.components);
    statusBar()->showMessage(tr("solved in %1 ms: %2, max f %3%4")
                                 .arg(time, QString::fromStdString(solveStatusName(r.status)))
                                 .arg(r.ratios.empty() ? 1.0 : r.ratios.front(), 0, 'g', 4)
                                 .arg(reused));
  }
  refreshSelection();
}

bool MainWindow::applySettings(const QString& text, const Settings& settings) {
  if (!session_) return false;
  if (auto refusal = session_->edit(text, settings)) {
    messages_->report(*refusal);
    statusBar()->showMessage(*refusal);
    refreshSelection();  // the panels show the settings that stayed
    return false;
  }
  // An automatic sweep that fits no direction leaves that volume unswept, not the edit refused.
  for (const std::string& reason : session_->system().unswept)
    messages_->report(tr("left unswept: %1").arg(QString::fromStdString(reason)),
                      MessagePanel::Severity::Warning);
  return true;
}

void MainWindow::adopt(std::unique_ptr<ModelSession> session, const QString& projectPath) {
  session_ = std::move(session);
  projectPath_ = projectPath;
  connect(session_.get(), &ModelSession::modelReplaced, this, [this] {
    // The old model is gone: every view takes the new one before anything draws.
    selection_.reset();
    draft_.clear();
    emphasized_.clear();
    solution_.reset();
    lastGood_.clear();
    hidden_.clear();
    view_->setModel(session_->sharedModel());
    overlayStructure_ = 0;  // the new scene has no overlay yet
    tree_->setModel(&session_->model());
  });
  connect(session_.get(), &ModelSession::changed, this, [this] {
    refreshModelViews();
    refreshSelection();
    solver_->request(session_->sharedModel(), session_->sharedSystem());
  });
  solution_.reset();
  lastGood_.clear();
  messages_->clear();  // the last model's messages are about ids this one does not share
  history_->setStack(session_->undoStack());
  undo_->setEnabled(false);
  connect(session_->undoStack(), &QUndoStack::canUndoChanged, undo_, &QAction::setEnabled);
  connect(session_->undoStack(), &QUndoStack::canRedoChanged, redo_, &QAction::setEnabled);
  connect(session_->undoStack(), &QUndoStack::undoTextChanged, this,
          [this](const QString& text) { undo_->setText(tr("&Undo %1").arg(text)); });
  connect(session_->undoStack(), &QUndoStack::redoTextChanged, this,
          [this](const QString& text) { redo_->setText(tr("&Redo %1").arg(text)); });
  connect(session_->undoStack(), &QUndoStack::indexChanged, this, [this] { autosaveDue_ = true; });
  redo_->setEnabled(false);
  draft_.clear();
  emphasized_.clear();
  const Model& model = session_->model();
  selection_.reset();
  hidden_.clear();
  view_->setModel(session_->sharedModel());
  overlayStructure_ = 0;
  tree_->setModel(&model);
  refreshModelViews();
  refreshSelection();
  solver_->setTimeLimit(kLiveTimeLimit);  // a longer limit asked for on the last model ends here
  solver_->request(session_->sharedModel(), session_->sharedSystem());
  const QString name = projectPath.isEmpty() ? session_->modelSpec() : projectPath;
  // "[*]": Qt shows the modified marker there while the undo stack has unsaved edits.
  setWindowTitle(tr("IA Studio - %1[*]").arg(name));
  setWindowModified(false);
  connect(session_->undoStack(), &QUndoStack::cleanChanged, this,
          [this](bool clean) { setWindowModified(!clean); });
  statusBar()->showMessage(tr("%1: %2 volumes, %3 surfaces, %4 curves, %5 vertices")
                               .arg(session_->modelSpec())
                               .arg(model.volumes().size())
                               .arg(model.surfaces().size())
                               .arg(model.curves().size())
                               .arg(model.vertices().size()));
  offerRecovery();
}

void MainWindow::select(std::optional<PickedEntity> entity) {
  if (!session_) return;
  selection_ = entity;
  tree_->selectEntity(entity);
  if (!entity || entity->kind != EntityKind::Curve || curves_->selectedCurves().size() < 2)
    curves_->selectCurve(entity && entity->kind == EntityKind::Curve ? std::optional<Id>(entity->id)
                                                                     : std::nullopt);
  refreshSelection();
}

void MainWindow::refreshModelViews() {
  if (!session_) return;
  const ConstraintSystem& system = session_->system();
  // A goal edit keeps the sweeps as drawn (the same structure, no designation in progress):
  // drawing them again was 12 ms and a redraw of the view's still picture on plate-holes-1000.
  if (system.structure != overlayStructure_ || !draft_.empty() || overlayDrafted_) {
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
    overlayStructure_ = system.structure;
    overlayDrafted_ = !draft_.empty();
  }
  constraints_->show(session_->sharedSystem());
  static const std::vector<long> none;
  const std::vector<long>& x = solution_ ? solution_->result.x : none;  // no copy
  curves_->show(&session_->model(), &system, x);
  histogram_->show(&system, x);
}

void MainWindow::refreshSelection() {
  if (!session_) {
    properties_->show(nullptr, nullptr, std::nullopt);
    editors_->setCurrentIndex(0);
    return;
  }
  const Model& model = session_->model();
  const std::optional<PickedEntity>& entity = selection_;
  const bool drawable =
      entity && (entity->kind == EntityKind::Surface || entity->kind == EntityKind::Curve);
  view_->setHighlight(drawable ? entity : std::nullopt);
  properties_->show(&model, &session_->system(), entity);
  if (entity && entity->kind == EntityKind::Surface) {
    const SurfaceAnalysis& a = session_->system().surfaces[entity->id];
    const SurfaceOverlay overlay = makeSurfaceOverlay(model, a);
    view_->setSurfaceOverlay(&overlay);
    surfacePanel_->show(model, session_->system(), session_->settings(), entity->id);
    editors_->setCurrentWidget(surfacePanel_);
  } else if (entity && entity->kind == EntityKind::Curve) {
    view_->setSurfaceOverlay(nullptr);
    curvePanel_->show(model, session_->system(), session_->settings(), entity->id);
    const ConstraintSystem& system = session_->system();
    if (solution_ && solution_->result.x.size() == system.curves.size()) {
      curvePanel_->showIntervals(intervalOf(solution_->result.x, entity->id));
      const CurveLimits limits = curveLimits(system, solution_->result.x, entity->id);
      curvePanel_->showLimits(limits, system);
    } else if (solution_ && solver_->current())
      curvePanel_->showNoIntervals(
          tr("no intervals: %1 (see Messages)")
              .arg(QString::fromStdString(solveStatusName(solution_->result.status))));
    else
      curvePanel_->showNoIntervals(tr("(solving...)"));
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
