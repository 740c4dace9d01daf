// The main window's menu bar: File, Edit, Examples, Sweep, View and Help, every command with a
// sentence saying what it does (tooltip and status bar). The commands themselves are the
// window's methods; the size, volume, display and help entries are in their own files.

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>

#include "iastudio/examples.h"
#include "main_window.h"
#include "message_panel.h"
#include "model_session.h"
#include "save_dialog.h"
#include "vtk_view_widget.h"

namespace iastudio::ui {

QAction* MainWindow::describe(QAction* action, const QString& what) {
  action->setToolTip(what);
  action->setStatusTip(what);
  return action;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  auto askSavePath = [this] {
    return askSaveFileName(this, tr("Save project"), tr("IA Studio projects (*.iaproj)"));
  };
  QAction* open = describe(
      file->addAction(
          tr("&Open model..."), this,
          [this] {
            const QString path = QFileDialog::getOpenFileName(
                this, tr("Open model"), QString(),
                tr("CAD models (*.step *.stp *.step.gz *.stp.gz *.brep *.brp);;All files (*)"));
            if (!path.isEmpty()) openModel(path);
          }),
      tr("Open a STEP or BREP model (gzipped too); its settings start empty"));
  open->setShortcut(QKeySequence::Open);
  describe(file->addAction(tr("Open &project..."), this,
                           [this] {
                             const QString path =
                                 QFileDialog::getOpenFileName(this, tr("Open project"), QString(),
                                                              tr("IA Studio projects (*.iaproj)"));
                             if (!path.isEmpty()) openProject(path);
                           }),
           tr("Open a project: its model with the settings and user rows saved beside it"));
  QAction* save = describe(
      file->addAction(tr("&Save project"), this,
                      [this, askSavePath] {
                        const QString path = projectPath_.isEmpty() ? askSavePath() : projectPath_;
                        if (!path.isEmpty()) saveProject(path);
                      }),
      tr("Save the settings and user rows with a reference to the model (never the model file)"));
  save->setShortcut(QKeySequence::Save);
  describe(file->addAction(tr("Save project &as..."), this,
                           [this, askSavePath] {
                             const QString path = askSavePath();
                             if (!path.isEmpty()) saveProject(path);
                           }),
           tr("Save the project under a new name"));
  file->addSeparator();
  QAction* merge =
      file->addAction(tr("Imprint and &merge volumes"), this, [this] { imprintAndMergeVolumes(); });
  describe(merge, tr("Share the surfaces and curves where volumes touch, as Cubit's "
                     "imprint all; merge all (undoable)"));
  file->addSeparator();
  describe(
      file->addAction(tr("Load settings..."), this,
                      [this] {
                        if (!session_) return;
                        const QString path =
                            QFileDialog::getOpenFileName(this, tr("Load settings"), QString(),
                                                         tr("Settings (*.json);;All files (*)"));
                        if (!path.isEmpty()) loadSettings(path);
                      }),
      tr("Replace the settings by a settings file (the CLI's --settings), as one undoable edit"));
  describe(file->addAction(tr("Save settings..."), this,
                           [this] {
                             if (!session_) return;
                             const QString path = askSaveFileName(this, tr("Save settings"),
                                                                  tr("Settings (*.json)"));
                             if (!path.isEmpty()) saveSettings(path);
                           }),
           tr("Write the settings as a file the CLI reads with --settings"));
  describe(file->addAction(tr("Export &intervals..."), this,
                           [this] {
                             if (!session_) return;
                             const QString path = askSaveFileName(
                                 this, tr("Export intervals"),
                                 tr("Cubit journal (*.jou);;Gmsh geometry (*.geo);;JSON (*.json)"));
                             if (!path.isEmpty()) exportIntervalsTo(path);
                           }),
           tr("Write the solved intervals as a Cubit journal, a Gmsh geometry or JSON"));
  // The size asked, then the file: the view as a PNG, with the quality histogram inset or not.
  auto askAndExportImage = [this](bool withHistogram) {
    if (!session_) return;
    bool ok = false;
    const QString size = QInputDialog::getText(
        this, tr("Export image"), tr("Size (width x height)"), QLineEdit::Normal, "1600x1200", &ok);
    if (!ok) return;
    const QStringList parts = size.toLower().split('x');
    bool wide = false, high = false;
    if (parts.size() == 2) parts[0].trimmed().toInt(&wide), parts[1].trimmed().toInt(&high);
    if (!wide || !high) {
      reportError(tr("image size '%1': expected WIDTHxHEIGHT in pixels, e.g. 1600x1200").arg(size));
      return;
    }
    const QString path = askSaveFileName(this, tr("Export image"), tr("PNG images (*.png)"));
    if (!path.isEmpty())
      exportImage(path, parts[0].trimmed().toInt(), parts[1].trimmed().toInt(), withHistogram);
  };
  describe(file->addAction(tr("Export &image..."), this,
                           [askAndExportImage] { askAndExportImage(false); }),
           tr("Render the view as it is to a PNG of a chosen size"));
  describe(file->addAction(tr("Export image with &histogram..."), this,
                           [askAndExportImage] { askAndExportImage(true); }),
           tr("The same picture with the quality histogram (f of every curve) in its lower right "
              "corner, for a report"));
  file->addSeparator();
  QAction* quit = describe(file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows),
                           tr("Close every window (unsaved edits are asked about first)"));
  quit->setShortcut(QKeySequence::Quit);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  undo_ = describe(edit->addAction(tr("&Undo"), this,
                                   [this] {
                                     if (session_) session_->undoStack()->undo();
                                   }),
                   tr("Take back the last edit (the History dock lists them)"));
  undo_->setShortcut(QKeySequence::Undo);
  undo_->setEnabled(false);
  redo_ = describe(edit->addAction(tr("&Redo"), this,
                                   [this] {
                                     if (session_) session_->undoStack()->redo();
                                   }),
                   tr("Make the edit taken back again"));
  redo_->setShortcut(QKeySequence::Redo);
  redo_->setEnabled(false);
  edit->addSeparator();
  addSizeActions(edit);

  QMenu* examples = menuBar()->addMenu(tr("&Examples"));
  for (const ExampleInfo& info : listExamples()) {
    QString name = QString::fromStdString(info.name);
    if (name == "plate-holes-N") name = "plate-holes-16";
    if (name == "stacked-blocks-N") name = "stacked-blocks-4";
    QAction* action =
        examples->addAction(name, this, [this, name] { openModel("example:" + name); });
    describe(action, QString::fromStdString(info.description));
  }

  QMenu* sweep = menuBar()->addMenu(tr("&Sweep"));
  describe(sweep->addAction(tr("Sweep along -z"), this,
                            [this] {
                              sweepAll(Vec3{0, 0, -1});
                            }),
           tr("Sweep every volume downwards: top faces are sources, bottom faces targets"));
  describe(sweep->addAction(
               tr("Sweep along direction..."), this,
               [this] {
                 bool ok = false;
                 const QString text =
                     QInputDialog::getText(this, tr("Sweep direction"), tr("x, y, z"),
                                           QLineEdit::Normal, "0, 0, -1", &ok);
                 if (!ok) return;
                 const QStringList parts = text.split(',');
                 if (parts.size() != 3) {
                   messages_->report(tr("sweep direction '%1': expected x, y, z").arg(text));
                   return;
                 }
                 sweepAll(Vec3{parts[0].toDouble(), parts[1].toDouble(), parts[2].toDouble()});
               }),
           tr("Sweep every volume along a direction you type"));
  describe(sweep->addAction(tr("Automatic sweep"), this, [this] { sweepAll(std::nullopt); }),
           tr("Find a sweep direction for every volume (volumes with none stay on their schemes)"));
  designate_ = describe(
      sweep->addAction(tr("Designate by picking (click: source, Ctrl+click: target)")),
      tr("Pick source and target faces in the view; the sweep applies when both are picked"));
  designate_->setCheckable(true);
  connect(designate_, &QAction::toggled, this, &MainWindow::setDesignating);
  describe(sweep->addAction(tr("Clear sweeps"), this,
                            [this] {
                              if (!session_) return;
                              Settings s = session_->settings();
                              s.sweeps.clear();
                              draft_.clear();
                              applySettings(tr("Clear sweeps"), s);
                            }),
           tr("Drop every sweep (one undoable edit)"));

  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  const std::pair<const char*, CameraView> views[] = {{"&Iso", CameraView::Iso},
                                                      {"&Top", CameraView::Top},
                                                      {"&Front", CameraView::Front},
                                                      {"&Right", CameraView::Right}};
  for (const auto& [label, cameraView] : views) {
    const CameraView v = cameraView;
    describe(viewMenu->addAction(tr(label), this, [this, v] { view_->setCameraView(v); }),
             tr("Look at the whole model from this side"))
        ->setShortcut(QKeySequence(QString("Alt+%1").arg(static_cast<int>(v) + 1)));
  }
  viewMenu->addSeparator();
  describe(viewMenu->addAction(tr("Clear selection"), this, [this] { select(std::nullopt); }),
           tr("Select nothing: the view drops its highlight and the panels their entity"));
  viewMenu->addSeparator();
  colorByRatio_ =
      viewMenu->addAction(tr("&Colour curves by f"), this, [this] { showCurveColors(); });
  colorByRatio_->setCheckable(true);
  describe(colorByRatio_, tr("Green at the goal, yellow at f = 1.5, red from f = 2"));
  viewMenu->addSeparator();
  addSurfaceDisplayActions(viewMenu);
  viewMenu->addSeparator();
  addLayerActions(viewMenu);
  addPickFilterActions(viewMenu);
  viewMenu->addSeparator();
  addVolumeActions(viewMenu);
  addHelpMenu();
  for (QAction* top : menuBar()->actions())
    if (top->menu()) top->menu()->setToolTipsVisible(true);
}

}  // namespace iastudio::ui
