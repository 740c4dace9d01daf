// MainWindow's files: projects (save, open, autosave and crash recovery), settings files, and
// the exports of intervals and images. Split from main_window.cpp, which builds the window.
#include "main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QCryptographicHash>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QSaveFile>
#include <QStandardPaths>
#include <QStatusBar>
#include <algorithm>

#include "background_job.h"
#include "iastudio/error.h"
#include "iastudio/examples.h"
#include "iastudio/export.h"
#include "iastudio/model_io.h"
#include "iastudio/project.h"
#include "message_panel.h"
#include "model_session.h"
#include "offscreen_render.h"
#include "ratio_histogram.h"
#include "save_dialog.h"
#include "solve_runner.h"
#include "surface_overlay.h"
#include "sweep_overlay.h"
#include "vtk_view_widget.h"

namespace iastudio::ui {

namespace {
// The view's camera as the project file keeps it, and back.
ProjectCamera projectCameraOf(const CameraState& c) {
  ProjectCamera p;
  std::copy(c.position, c.position + 3, p.position.begin());
  std::copy(c.focalPoint, c.focalPoint + 3, p.focalPoint.begin());
  std::copy(c.viewUp, c.viewUp + 3, p.viewUp.begin());
  p.viewAngle = c.viewAngle;
  return p;
}
CameraState cameraStateOf(const ProjectCamera& p) {
  CameraState c;
  std::copy(p.position.begin(), p.position.end(), c.position);
  std::copy(p.focalPoint.begin(), p.focalPoint.end(), c.focalPoint);
  std::copy(p.viewUp.begin(), p.viewUp.end(), c.viewUp);
  c.viewAngle = p.viewAngle;
  return c;
}
}  // namespace

bool MainWindow::loadSettings(const QString& path) {
  if (!session_) return false;
  try {
    return applySettings(tr("Load settings from %1").arg(path),
                         readSettingsFile(path.toStdString()));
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

bool MainWindow::exportIntervalsTo(const QString& path) {
  if (!session_) return false;
  const bool current = solution_ && solver_->current();
  if (!current || solution_->result.x.empty()) {
    messages_->report(
        tr("%1: no intervals to export yet (%2)")
            .arg(path, current ? QString::fromStdString(solveStatusName(solution_->result.status))
                               : tr("still solving")));
    return false;
  }
  const QString suffix = QFileInfo(path).suffix().toLower();
  const std::string format = suffix == "jou" ? "cubit" : suffix == "geo" ? "gmsh" : "json";
  try {
    exportIntervals(session_->model(), session_->system(), *solution_, format, path.toStdString());
  } catch (const std::exception& e) {
    messages_->report(QString::fromStdString(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("wrote %1 (%2)").arg(path, QString::fromStdString(format)));
  return true;
}

bool MainWindow::exportImage(const QString& path, int width, int height, bool withHistogram) {
  if (!session_) return false;
  const Model& model = session_->model();
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.camera = view_->cameraState();
  options.pixelScale = exportPixelScale(width, height, view_->width(), view_->height());
  // This process already talks to an X server for its windows; without one, Mesa's EGL.
  options.backend = qEnvironmentVariableIsSet("DISPLAY") ? RenderBackend::Glx : RenderBackend::Egl;
  const bool drawable = selection_ && (selection_->kind == EntityKind::Surface ||
                                       selection_->kind == EntityKind::Curve);
  if (drawable) options.highlight = selection_;
  if (selection_ && selection_->kind == EntityKind::Surface)
    options.overlay = makeSurfaceOverlay(model, session_->system().surfaces[selection_->id]);
  if (!session_->system().sweeps.empty())
    options.sweep = makeSweepOverlay(model, session_->system().sweeps);
  options.emphasizedCurves = emphasized_;
  if (solution_ && !solution_->result.x.empty()) options.intervals = solution_->result.x;
  options.curveRatios = curveRatios_;
  try {
    renderModelToPng(model, options, path.toStdString());
  } catch (const std::exception& e) {
    messages_->report(tr("cannot export the image: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  if (withHistogram && !options.intervals.empty() &&
      !insetHistogram(path, options.intervals, options.pixelScale))
    return false;
  statusBar()->showMessage(tr("wrote %1 (%2x%3)").arg(path).arg(width).arg(height));
  return true;
}

bool MainWindow::insetHistogram(const QString& path, const std::vector<long>& intervals,
                                double scale) {
  QImage image(path);
  if (image.isNull()) {
    messages_->report(tr("cannot export the image: %1 could not be read back").arg(path));
    return false;
  }
  // A histogram of its own at the inset's size (the docked one keeps its size), on a white card.
  RatioHistogram histogram;
  histogram.show(&session_->system(), intervals);
  // No smaller than the docked widget is designed for (its labels need that width), drawn at
  // the picture's pixel scale so that its text reads as the rest of the picture's.
  const int w = std::max(440, static_cast<int>(image.width() / 3 / scale)),
            h = std::max(190, static_cast<int>(image.height() / 4 / scale));
  histogram.resize(w, h);
  const QSize drawn(static_cast<int>(w * scale), static_cast<int>(h * scale));
  const QPoint at(image.width() - drawn.width() - 8, image.height() - drawn.height() - 8);
  {
    QPainter painter(&image);
    painter.fillRect(QRect(at, drawn).adjusted(-4, -4, 4, 4), QColor(250, 250, 250));
    painter.translate(at);
    painter.scale(scale, scale);
    histogram.render(&painter);
  }
  // Written beside the file and renamed over it, as every export: never half an image.
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
    messages_->report(tr("cannot export the image: %1: %2").arg(path, file.errorString()));
    return false;
  }
  return true;
}

bool MainWindow::openModel(const QString& spec) {
  auto stop = std::make_shared<std::atomic<bool>>(false);
  return openInBackground(
      spec,
      [spec, stop] {
        Model model = loadModel(spec.toStdString(), stop.get());
        // A built-in example comes with its intended sweep (as surface ids); other models start
        // without one.
        Settings settings;
        for (const SweepSpec& d : intendedSweeps(model))
          settings.sweeps[d.volume] = {d.volume, d.sources, d.targets, std::nullopt, false, {}};
        return OpenedModel{prepareModel(std::move(model), std::move(settings)), spec, false,
                           std::nullopt};
      },
      stop, QString());
}

bool MainWindow::openProject(const QString& path) {
  auto stop = std::make_shared<std::atomic<bool>>(false);
  return openInBackground(
      path,
      [path, stop] {
        const Project project = readProject(path.toStdString());
        return OpenedModel{prepareModel(loadProjectModel(project, stop.get()), project.settings),
                           QString::fromStdString(project.modelSpec), project.merge,
                           project.camera};
      },
      stop, path);
}

bool MainWindow::openInBackground(const QString& what, const std::function<OpenedModel()>& job,
                                  const std::shared_ptr<std::atomic<bool>>& stop,
                                  const QString& projectPath) {
  std::optional<OpenedModel> opened;
  try {
    opened = runInBackground(this, tr("Opening %1...").arg(what), job, stop);
  } catch (const Cancelled&) {
    opened.reset();
  } catch (const std::exception& e) {
    reportError(QString::fromStdString(e.what()));
    return false;
  }
  if (!opened) {
    statusBar()->showMessage(tr("opening %1 cancelled").arg(what));
    return false;
  }
  adopt(std::make_unique<ModelSession>(std::move(opened->prepared), opened->modelSpec,
                                       opened->merged),
        projectPath);
  // A project reopens looking where it looked when saved.
  if (opened->camera) view_->setCameraState(cameraStateOf(*opened->camera));
  return true;
}

QString MainWindow::autosavePath() const {
  if (!session_) return {};
  if (!projectPath_.isEmpty()) return projectPath_ + ".autosave";
  QString dir = qEnvironmentVariable("IASTUDIO_AUTOSAVE_DIR");
  if (dir.isEmpty())
    dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/autosave";
  QDir().mkpath(dir);
  const QByteArray key =
      QCryptographicHash::hash(session_->modelSpec().toUtf8(), QCryptographicHash::Sha1).toHex();
  return dir + "/" + QString::fromLatin1(key.left(16)) + ".iaproj";
}

Project MainWindow::currentProject() const {
  Project p;
  std::string spec = session_->modelSpec().toStdString();
  if (spec.rfind("example:", 0) != 0)
    spec = QFileInfo(QString::fromStdString(spec)).absoluteFilePath().toStdString();
  p.modelSpec = spec;
  p.modelHash = contentHash(spec);
  p.settings = session_->settings();
  p.merge = session_->merged();
  // The intervals on screen, when they answer these settings (not a solve still running).
  if (solution_ && solver_->current()) p.solution = solution_->result.x;
  p.camera = projectCameraOf(view_->cameraState());
  return p;
}

bool MainWindow::saveProject(const QString& path) {
  if (!session_) return false;
  try {
    writeProject(currentProject(), path.toStdString());
  } catch (const std::exception& e) {
    messages_->report(QString::fromStdString(e.what()));
    return false;
  }
  const QString oldAutosave = autosavePath();
  projectPath_ = path;
  QFile::remove(oldAutosave);
  QFile::remove(autosavePath());
  session_->undoStack()->setClean();
  setWindowTitle(tr("IA Studio - %1[*]").arg(path));
  statusBar()->showMessage(tr("saved %1").arg(path));
  return true;
}

bool MainWindow::autosaveNow() {
  if (!session_ || session_->undoStack()->isClean() || !autosaveDue_) return false;
  try {
    writeProject(currentProject(), autosavePath().toStdString());
  } catch (const std::exception& e) {
    messages_->report(tr("autosave failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  autosaveDue_ = false;
  return true;
}

void MainWindow::offerRecovery() {
  const QString path = autosavePath();
  if (path.isEmpty() || !QFile::exists(path)) return;
  if (!projectPath_.isEmpty() &&
      QFileInfo(path).lastModified() < QFileInfo(projectPath_).lastModified()) {
    QFile::remove(path);  // older than the saved project: nothing to recover
    return;
  }
  const QString question =
      tr("Unsaved edits of %1 were kept when IA Studio stopped (autosaved %2). Restore them?")
          .arg(session_->modelSpec(),
               QFileInfo(path).lastModified().toString("yyyy-MM-dd HH:mm:ss"));
  const bool restore = recoveryChooser_ ? recoveryChooser_(question)
                                        : QMessageBox::question(this, tr("Recover edits"),
                                                                question) == QMessageBox::Yes;
  if (!restore) {
    QFile::remove(path);
    return;
  }
  try {
    const Project saved = readProject(path.toStdString());
    // Edits made after a merge name the merged ids: merge first.
    if (saved.merge && !session_->merged() && !imprintAndMergeVolumes()) return;
    if (auto refusal = session_->edit(tr("Restore autosaved edits"), saved.settings))
      messages_->report(*refusal);
  } catch (const std::exception& e) {
    messages_->report(QString::fromStdString(e.what()));
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (session_ && !session_->undoStack()->isClean()) {
    // Name the project, never the model file: the model file is never written, and a prompt
    // naming it reads as if it would be overwritten.
    const QString question =
        projectPath_.isEmpty()
            ? tr("The edits to the settings of %1 are not saved. Save them as a project "
                 "(.iaproj) before closing? The model file itself is never changed.")
                  .arg(session_->modelSpec())
            : tr("Save the edits to the project %1 before closing?").arg(projectPath_);
    const int answer =
        closeChooser_
            ? closeChooser_(question)
            : QMessageBox::question(this, tr("Unsaved edits"), question,
                                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel) {
      event->ignore();
      return;
    }
    if (answer == QMessageBox::Save) {
      QString path = projectPath_;
      if (path.isEmpty())
        path = askSaveFileName(this, tr("Save project"), tr("IA Studio projects (*.iaproj)"));
      if (path.isEmpty() || !saveProject(path)) {
        event->ignore();
        return;
      }
    }
  }
  // Saved, discarded on purpose, or nothing to save: an autosave would only offer stale edits.
  if (session_) QFile::remove(autosavePath());
  event->accept();
}

}  // namespace iastudio::ui
