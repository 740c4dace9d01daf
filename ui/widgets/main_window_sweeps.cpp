// The main window's sweep designation: every volume along a direction or automatically, and
// picking sources and targets by clicking (a draft until each volume has both).

#include <QStatusBar>
#include <algorithm>

#include "main_window.h"
#include "message_panel.h"
#include "model_session.h"

namespace iastudio::ui {

void MainWindow::sweepAll(std::optional<Vec3> direction) {
  if (!session_) return;
  Settings s = session_->settings();
  for (const Volume& v : session_->model().volumes()) {
    SweepSpec w;
    w.volume = v.id;
    w.direction = direction;
    w.automatic = !direction;
    s.sweeps[v.id] = w;
  }
  draft_.clear();
  applySettings(
      direction
          ? tr("Sweep along (%1, %2, %3)").arg(direction->x).arg(direction->y).arg(direction->z)
          : tr("Sweep automatically"),
      s);
}

void MainWindow::setDesignating(bool on) {
  if (designate_ && designate_->isChecked() != on) designate_->setChecked(on);
  if (!on || !session_) return;
  // Start from what the engine designated (by direction or automatically), as explicit ids.
  draft_.clear();
  for (const VolumeSweep& sweep : session_->system().sweeps)
    draft_[sweep.spec.volume] = {
        sweep.spec.volume, sweep.spec.sources, sweep.spec.targets, std::nullopt, false, {}};
  statusBar()->showMessage(
      tr("Designating sweeps: click a surface for a source, Ctrl+click for a target"));
}

void MainWindow::toggleSweepRole(Id surface, bool target) {
  if (!session_) return;
  const Id volume = session_->model().surface(surface).volume;
  SweepSpec& w = draft_[volume];
  w.volume = volume;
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
  if (auto refusal = session_->edit(tr("Designate the sweep of volume %1").arg(volume), s)) {
    messages_->report(*refusal);
    statusBar()->showMessage(*refusal);
    refreshModelViews();
  }
}

}  // namespace iastudio::ui
