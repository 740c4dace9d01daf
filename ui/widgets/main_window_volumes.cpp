// The main window's assembly commands: imprint and merge, which volumes are drawn, and how
// surfaces are (shaded, transparent, wireframe).

#include <QActionGroup>
#include <QMenu>
#include <QStatusBar>
#include <algorithm>
#include <tuple>

#include "background_job.h"
#include "iastudio/merge.h"
#include "main_window.h"
#include "message_panel.h"
#include "model_session.h"
#include "vtk_view_widget.h"

namespace iastudio::ui {

void MainWindow::addVolumeActions(QMenu* view) {
  describe(view->addAction(tr("&Hide the selection's volume"), this,
                           [this] {
                             for (Id v : selectedVolumes()) hidden_.insert(v);
                             view_->setHiddenVolumes(hidden_);
                           }),
           tr("Hide the volume of the selected entity, to look inside an assembly"));
  describe(view->addAction(tr("&Isolate the selection's volume"), this,
                           [this] {
                             const std::vector<Id> keep = selectedVolumes();
                             if (!session_ || keep.empty()) return;
                             hidden_.clear();
                             for (const Volume& v : session_->model().volumes())
                               if (std::find(keep.begin(), keep.end(), v.id) == keep.end())
                                 hidden_.insert(v.id);
                             view_->setHiddenVolumes(hidden_);
                           }),
           tr("Show only the volume of the selected entity"));
  describe(view->addAction(tr("Show &all volumes"), this,
                           [this] {
                             hidden_.clear();
                             view_->setHiddenVolumes(hidden_);
                           }),
           tr("Show every hidden volume again"));
}

void MainWindow::addSurfaceDisplayActions(QMenu* view) {
  auto* group = new QActionGroup(this);
  const std::tuple<const char*, SurfaceDisplay, const char*, const char*> modes[] = {
      {"&Shaded surfaces", SurfaceDisplay::Shaded, "Ctrl+1", "Opaque surfaces, lit"},
      {"&Transparent surfaces", SurfaceDisplay::Transparent, "Ctrl+2",
       "See through the solid: hidden holes, targets and paths"},
      {"&Wireframe (curves only)", SurfaceDisplay::Wireframe, "Ctrl+3",
       "Curves and markers without surfaces"}};
  for (const auto& [label, mode, shortcut, what] : modes) {
    const SurfaceDisplay d = mode;
    QAction* action = describe(
        view->addAction(tr(label), this, [this, d] { view_->setSurfaceDisplay(d); }), tr(what));
    action->setCheckable(true);
    action->setChecked(d == SurfaceDisplay::Shaded);
    action->setShortcut(QKeySequence(shortcut));
    group->addAction(action);
  }
}

void MainWindow::addLayerActions(QMenu* view) {
  QMenu* show = view->addMenu(tr("S&how"));
  show->setToolTipsVisible(true);
  describe(show->menuAction(),
           tr("Draw or leave out each overlay: markers, paths, legend, counts"));
  const std::tuple<const char*, SceneLayer, const char*> layers[] = {
      {"Sweep &markers", SceneLayer::SweepMarkers,
       "Super- and sub-vertex spheres, their ties and the source/target labels"},
      {"Sweep &paths", SceneLayer::SweepPaths, "The edge paths the sweep graph search found"},
      {"&Legend", SceneLayer::Legend, "The linking-set legend, top left"},
      {"&Intervals", SceneLayer::Intervals, "Node marks along the curves and interval counts"}};
  for (const auto& [label, layer, what] : layers) {
    const SceneLayer l = layer;
    QAction* action = describe(show->addAction(tr(label)), tr(what));
    action->setCheckable(true);
    action->setChecked(true);
    connect(action, &QAction::toggled, this, [this, l](bool on) { view_->setLayerVisible(l, on); });
  }
}

void MainWindow::addPickFilterActions(QMenu* view) {
  auto* group = new QActionGroup(this);
  const std::tuple<const char*, PickFilter, const char*> filters[] = {
      {"Pick curves an&d surfaces", PickFilter::CurvesAndSurfaces,
       "A click selects the curve near the pointer, else the surface under it"},
      {"Pick curves o&nly", PickFilter::CurvesOnly, "Clicks and hovering find curves only"},
      {"Pick surfaces onl&y", PickFilter::SurfacesOnly,
       "Clicks and hovering find surfaces only, also right beside their curves"}};
  for (const auto& [label, filter, what] : filters) {
    const PickFilter f = filter;
    QAction* action = describe(
        view->addAction(tr(label), this, [this, f] { view_->setPickFilter(f); }), tr(what));
    action->setCheckable(true);
    action->setChecked(f == PickFilter::CurvesAndSurfaces);
    group->addAction(action);
  }
}

bool MainWindow::imprintAndMergeVolumes() {
  if (!session_) return false;
  if (session_->model().volumes().size() < 2) {
    reportError(tr("%1 has one volume: nothing to merge").arg(session_->modelSpec()));
    return false;
  }
  // The job shares the session's model: immutable, so valid whatever the session does meanwhile.
  const std::shared_ptr<const Model> model = session_->sharedModel();
  const ModelSession* asked = session_.get();
  try {
    // No Cancel: OpenCASCADE's gluing cannot be stopped part-way.
    MergeResult merged = *runInBackground(
        this, tr("Imprinting and merging %1 volumes...").arg(model->volumes().size()), [model] {
          MergeResult result = imprintAndMerge(*model);
          result.model.prepareDisplay();  // off the GUI thread too
          return result;
        });
    if (session_.get() != asked) return false;  // another model was opened meanwhile
    const size_t contacts = merged.contacts.size();
    const SharedEntities shared = sharedEntities(merged.model);
    if (auto refusal = session_->adoptMerged(tr("Imprint and merge"), std::move(merged.model))) {
      reportError(*refusal);
      return false;
    }
    statusBar()->showMessage(tr("merged %1 touching surface pairs: %2 surfaces and %3 curves "
                                "shared between volumes")
                                 .arg(contacts)
                                 .arg(shared.surfaces.size())
                                 .arg(shared.curves.size()));
    return true;
  } catch (const std::exception& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
}

std::vector<Id> MainWindow::selectedVolumes() const {
  if (!session_ || !selection_) return {};
  const Model& m = session_->model();
  switch (selection_->kind) {
    case EntityKind::Volume:
      return {m.volume(selection_->id).id};
    case EntityKind::Surface:
      return {m.surface(selection_->id).volume};  // a merged surface: its first volume
    case EntityKind::Curve: {
      const std::vector<Id> volumes = curveVolumes(m, m.curve(selection_->id));
      return volumes.empty() ? std::vector<Id>{} : std::vector<Id>{volumes.front()};
    }
    default:
      return {};
  }
}

}  // namespace iastudio::ui
