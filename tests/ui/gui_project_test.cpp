// Work that must not be lost: undo/redo with save and reopen, bad projects and unwritable paths,
// exported images and intervals, and crash recovery of a killed GUI process.
#include "gui_fixture.h"
#include "model_scene.h"
#include "save_dialog.h"

using namespace iastudio;
using namespace iastudio::ui;
using namespace guitest;

TEST_F(GuiTest, FiveEditsUndoThreeRedoOneSaveAndReopen) {
  auto edit = [&](const QString& text, auto change) {
    Settings s = window_->session()->settings();
    change(s);
    ASSERT_TRUE(window_->applySettings(text, s)) << window_->messages()->latest().toStdString();
  };
  edit("Edit curve 3", [](Settings& s) { s.curves[3].intervals = 8; });
  edit("Edit curve 5", [](Settings& s) {
    s.curves[5] = {std::nullopt, 6.0, Firmness::Hard, std::nullopt, std::nullopt};
  });
  const Settings afterTwo = window_->session()->settings();
  edit("Set the scheme of surface 4 to pave",
       [](Settings& s) { s.surfaces[4].scheme = Scheme::Pave; });
  const Settings afterThree = window_->session()->settings();
  edit("Sweep along (0, 0, -1)", [](Settings& s) {
    s.sweeps.clear(), s.sweeps[1].direction = Vec3{0, 0, -1};
  });
  edit("Edit curve 7", [](Settings& s) { s.curves[7].lo = 3; });
  QUndoStack* stack = window_->session()->undoStack();
  EXPECT_EQ(stack->count(), 5);
  EXPECT_EQ(menuAction(*window_, "&Undo")->text(), "&Undo Edit curve 7");
  for (int i = 0; i < 3; ++i) menuAction(*window_, "&Undo")->trigger();
  EXPECT_EQ(settingsToJson(window_->session()->settings()), settingsToJson(afterTwo));
  menuAction(*window_, "&Redo")->trigger();
  EXPECT_EQ(settingsToJson(window_->session()->settings()), settingsToJson(afterThree));
  EXPECT_EQ(window_->session()->system().surfaces[4].scheme, Scheme::Pave);

  QTemporaryDir dir;
  const QString project = dir.filePath("cam.iaproj");
  const std::vector<long> solvedBeforeSaving = waitForSolution(*window_).result.x;
  // A camera of the user's own (not a standard view): the project keeps it.
  CameraState camera = window_->view()->cameraState();
  camera.position[0] += 3, camera.position[2] -= 1;
  window_->view()->setCameraState(camera);
  ASSERT_TRUE(window_->saveProject(project));
  EXPECT_EQ(readProject(project.toStdString()).solution, solvedBeforeSaving);  // the last solution
  EXPECT_TRUE(stack->isClean());
  const std::string before = systemText(window_->session()->system());
  MainWindow reopened;
  reopened.setErrorReporter([](const QString& m) { ADD_FAILURE() << m.toStdString(); });
  ASSERT_TRUE(reopened.openProject(project));
  EXPECT_EQ(settingsToJson(reopened.session()->settings()), settingsToJson(afterThree));
  EXPECT_EQ(systemText(reopened.session()->system()), before);
  EXPECT_TRUE(reopened.session()->undoStack()->isClean());
  // ... looking from where it looked ...
  const CameraState back = reopened.view()->cameraState();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(back.position[i], window_->view()->cameraState().position[i], 1e-9);
    EXPECT_NEAR(back.focalPoint[i], camera.focalPoint[i], 1e-9);
  }
  EXPECT_NEAR(back.position[0], camera.position[0], 1e-9);
  // ... and the same intervals.
  const std::vector<long> intervals = waitForSolution(*window_).result.x;
  ASSERT_FALSE(intervals.empty());
  EXPECT_EQ(waitForSolution(reopened).result.x, intervals);
}

TEST_F(GuiTest, BadProjectsAndUnwritablePathsAreReportedAndNothingIsLost) {
  QTemporaryDir dir;
  const QString corrupt = dir.filePath("corrupt.iaproj");
  {
    QFile f(corrupt);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"iastudio-project/1\", \"model\": ");
  }
  EXPECT_FALSE(window_->openProject(corrupt));
  EXPECT_TRUE(errors_.back().contains("not a project file")) << errors_.back().toStdString();
  const QString newer = dir.filePath("newer.iaproj");
  {
    QFile f(newer);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(
        R"({"format": "iastudio-project/9", "model": {"spec": "example:l-block", "hash": "example"}})");
  }
  EXPECT_FALSE(window_->openProject(newer));
  EXPECT_TRUE(errors_.back().contains("written by a newer IA Studio"))
      << errors_.back().toStdString();
  // The model file changed since the project was saved: reported, not applied.
  const QString step = dir.filePath("part.step");
  writeStep(buildExample("l-block"), step.toStdString());
  ASSERT_TRUE(window_->openModel(step));
  const QString project = dir.filePath("part.iaproj");
  ASSERT_TRUE(window_->saveProject(project));
  writeStep(buildExample("through-hole-block"), step.toStdString());
  MainWindow other;
  QStringList otherErrors;
  other.setErrorReporter([&](const QString& m) { otherErrors << m; });
  EXPECT_FALSE(other.openProject(project));
  ASSERT_EQ(otherErrors.size(), 1);
  EXPECT_TRUE(otherErrors.front().contains("changed since the project was saved"))
      << otherErrors.front().toStdString();
  // An unwritable path: reported, the open project and its file stay as they were.
  const QByteArray saved = [&] {
    QFile f(project);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return f.readAll();
  }();
  EXPECT_FALSE(window_->saveProject("/nonexistent-dir/x.iaproj"));
  EXPECT_TRUE(window_->messages()->latest().startsWith("/nonexistent-dir/x.iaproj: cannot write"));
  EXPECT_EQ(window_->projectPath(), project);
  QFile f(project);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll(), saved);
}

TEST_F(GuiTest, ExportedImagesShowWhatTheViewShows) {
  waitForSolution(*window_);
  // The opened example with its sweep, iso camera: the same picture as the CLI's render test
  // (a view wider than tall frames the model independently of its exact size, as the CLI does).
  window_->resize(1700, 800);
  QApplication::processEvents();
  ASSERT_GT(window_->view()->width(), window_->view()->height());
  window_->view()->grabFramebuffer();
  const std::string out = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-export-cam-shaft-sweep.png";
  ASSERT_TRUE(window_->exportImage(QString::fromStdString(out), 480, 360))
      << window_->messages()->latest().toStdString();
  QImage image(QString::fromStdString(out));
  EXPECT_EQ(image.size(), QSize(480, 360));
  const ImageComparison same = compareWithBaseline(
      out, std::string(IASTUDIO_BASELINE_DIR) + "/cam-shaft-solved.png", 0.15, comparisonDir());
  EXPECT_TRUE(same.passed) << same.message;
  // A selected surface (glyphs, labels) and a constraint row (thick curves) show in the export too.
  window_->select(PickedEntity{EntityKind::Surface, camFlank(*window_->model())});
  const std::string selected = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-export-selected.png";
  ASSERT_TRUE(window_->exportImage(QString::fromStdString(selected), 480, 360));
  const ImageComparison differs =
      compareWithBaseline(selected, std::string(IASTUDIO_BASELINE_DIR) + "/cam-shaft-solved.png",
                          0.15, comparisonDir());
  EXPECT_FALSE(differs.passed) << differs.message;
  EXPECT_FALSE(window_->exportImage("/nonexistent-dir/x.png", 100, 100));
  EXPECT_TRUE(window_->messages()->latest().contains("cannot export the image"))
      << window_->messages()->latest().toStdString();
}

TEST_F(GuiTest, IntervalsAreExportedForCubitGmshAndJson) {
  const std::vector<long> x = waitForSolution(*window_).result.x;
  QTemporaryDir dir;
  ASSERT_TRUE(window_->exportIntervalsTo(dir.filePath("cam.geo")));
  ASSERT_TRUE(window_->exportIntervalsTo(dir.filePath("cam.jou")));
  ASSERT_TRUE(window_->exportIntervalsTo(dir.filePath("cam.json")));
  auto text = [&](const QString& name) {
    QFile f(dir.filePath(name));
    EXPECT_TRUE(f.open(QIODevice::ReadOnly));
    return QString::fromUtf8(f.readAll());
  };
  EXPECT_TRUE(text("cam.geo").contains(QString("Transfinite Curve{ia_c1} = %1;").arg(x[0] + 1)));
  EXPECT_TRUE(text("cam.jou").contains(QString("curve 1 interval %1\n").arg(x[0])));
  EXPECT_TRUE(
      text("cam.jou").contains("volume 1 scheme sweep source surface 5 9 target surface 4"));
  // The solve --json document: status, every curve's intervals, every row satisfied.
  const QJsonObject json = QJsonDocument::fromJson(text("cam.json").toUtf8()).object();
  EXPECT_EQ(json["status"].toString(), "optimal");
  const QJsonArray curves = json["curves"].toArray();
  ASSERT_EQ(curves.size(), static_cast<int>(x.size()));
  for (int i = 0; i < curves.size(); ++i)
    EXPECT_EQ(curves[i].toObject()["intervals"].toInt(), x[static_cast<size_t>(i)]) << i;
  for (const QJsonValue row : json["constraints"].toArray())
    EXPECT_TRUE(row.toObject()["satisfied"].toBool())
        << row.toObject()["text"].toString().toStdString();
  EXPECT_TRUE(QFile::exists(dir.filePath("cam.geo.brep")));  // the example's geometry for Gmsh
  EXPECT_TRUE(QFile::exists(dir.filePath("cam.jou.step")));  // and for Cubit
  EXPECT_FALSE(window_->exportIntervalsTo("/nonexistent-dir/cam.geo"));
  EXPECT_TRUE(window_->messages()->latest().contains("cannot write"))
      << window_->messages()->latest().toStdString();
}

TEST(GuiRecovery, EditsOfAKilledProcessAreOfferedBackAndRestored) {
  QTemporaryDir dir;
  qputenv("IASTUDIO_AUTOSAVE_DIR", dir.path().toUtf8());
  qputenv("IASTUDIO_AUTOSAVE_MS", "100");
  QProcess helper;
  helper.start(IASTUDIO_CRASH_HELPER, {});
  ASSERT_TRUE(helper.waitForFinished(60000));
  EXPECT_EQ(helper.exitStatus(), QProcess::CrashExit);  // killed, not closed
  const QString autosave = QString::fromUtf8(helper.readAllStandardOutput()).trimmed();
  ASSERT_TRUE(QFile::exists(autosave)) << autosave.toStdString();

  MainWindow window;
  QString asked;
  window.setRecoveryChooser([&](const QString& question) {
    asked = question;
    return true;
  });
  ASSERT_TRUE(window.openModel("example:l-block"));
  EXPECT_TRUE(asked.contains("Unsaved edits of example:l-block")) << asked.toStdString();
  EXPECT_EQ(window.session()->settings().curves.at(1).intervals, 9.0);
  EXPECT_EQ(window.session()->settings().surfaces.at(8).loopMin, 14);
  // The restore is itself an edit: undo goes back to the model as opened.
  EXPECT_EQ(window.session()->undoStack()->undoText(), "Restore autosaved edits");
  window.session()->undoStack()->undo();
  EXPECT_FALSE(window.session()->settings().curves.count(1));
  // Closing without saving (discard) removes the autosave: nothing is offered next time.
  // The prompt offers a project and says the model file is not written.
  window.session()->undoStack()->redo();
  QString prompt;
  window.setCloseChooser([&](const QString& question) {
    prompt = question;
    return static_cast<int>(QMessageBox::Discard);
  });
  EXPECT_TRUE(window.close());
  EXPECT_TRUE(prompt.contains("Save them as a project (.iaproj)")) << prompt.toStdString();
  EXPECT_TRUE(prompt.contains("example:l-block"));
  EXPECT_TRUE(prompt.contains("The model file itself is never changed"));
  EXPECT_FALSE(QFile::exists(autosave));
  qunsetenv("IASTUDIO_AUTOSAVE_DIR");
  qunsetenv("IASTUDIO_AUTOSAVE_MS");
}

TEST_F(GuiTest, ImprintAndMergeIsOneUndoableStepAndAMergedProjectReopensMerged) {
  const QString boxes = QString(IASTUDIO_DATA_DIR) + "/two-touching-boxes.step";
  ASSERT_TRUE(window_->openModel(boxes));
  EXPECT_EQ(window_->session()->model().surfaces().size(), 12u);
  Settings s = window_->session()->settings();
  s.curves[3].intervals = 5;  // a curve id the merge renumbers: dropped with the old model
  s.sweeps[2].direction = Vec3{0, 0, -1};  // by volume: kept
  ASSERT_TRUE(window_->applySettings("Edit curve 3", s));
  const std::shared_ptr<const Model> unmerged = window_->session()->sharedModel();
  menuAction(*window_, "Imprint and &merge volumes")->trigger();
  ASSERT_TRUE(window_->session()->merged()) << window_->messages()->latest().toStdString();
  const Model& merged = window_->session()->model();
  EXPECT_EQ(merged.surfaces().size(), 11u);
  // The merge made a new model: whoever held the old one (a running solve) holds it intact.
  EXPECT_NE(&merged, unmerged.get());
  EXPECT_EQ(unmerged->surfaces().size(), 12u);
  EXPECT_EQ(window_->view()->scene()->model(), &merged);
  EXPECT_EQ(window_->session()->settings().curves.count(3), 0u);
  EXPECT_EQ(window_->session()->settings().sweeps.count(2), 1u);
  EXPECT_EQ(window_->view()->scene()->hiddenVolumes().size(), 0u);
  // The view and the tree draw the merged model: selecting its shared surface works.
  Id shared = 0;
  for (const Surface& f : merged.surfaces())
    if (f.volumes.size() == 2) shared = f.id;
  ASSERT_NE(shared, 0);
  window_->select(PickedEntity{EntityKind::Surface, shared});
  EXPECT_TRUE(window_->properties()->toPlainText().contains("volume 1, volume 2 (merged)"))
      << window_->properties()->toPlainText().toStdString();
  // Isolating the selection's volume hides the other one; show all brings it back.
  menuAction(*window_, "&Isolate the selection's volume")->trigger();
  EXPECT_EQ(window_->view()->scene()->hiddenVolumes(), (std::set<Id>{2}));
  menuAction(*window_, "Show &all volumes")->trigger();
  EXPECT_TRUE(window_->view()->scene()->hiddenVolumes().empty());
  // Undo brings the unmerged model back with its curve setting; redo merges again.
  menuAction(*window_, "&Undo")->trigger();
  EXPECT_FALSE(window_->session()->merged());
  EXPECT_EQ(window_->session()->model().surfaces().size(), 12u);
  EXPECT_EQ(window_->session()->settings().curves.at(3).intervals, 5);
  menuAction(*window_, "&Redo")->trigger();
  ASSERT_TRUE(window_->session()->merged());
  // Saved and reopened: merged again, the same solution.
  QTemporaryDir dir;
  const QString project = dir.filePath("boxes.iaproj");
  const std::vector<long> solved = waitForSolution(*window_).result.x;
  ASSERT_TRUE(window_->saveProject(project));
  EXPECT_TRUE(readProject(project.toStdString()).merge);
  MainWindow reopened;
  reopened.setErrorReporter([](const QString& m) { ADD_FAILURE() << m.toStdString(); });
  ASSERT_TRUE(reopened.openProject(project));
  EXPECT_TRUE(reopened.session()->merged());
  EXPECT_EQ(reopened.session()->model().surfaces().size(), 11u);
  EXPECT_EQ(waitForSolution(reopened).result.x, solved);
}

TEST_F(GuiTest, AnOpenRunsBehindAProgressDialogWhoseCancelKeepsTheOpenModel) {
  // plate-holes-3000 (9,012 curves) takes seconds to build: the window keeps handling events
  // meanwhile (a 10 ms timer never waits for the load), the progress dialog shows, and Cancel
  // leaves the open model as it was.
  const std::string before = window_->session()->modelSpec().toStdString();
  const size_t curves = window_->model()->curves().size();
  QElapsedTimer clock;
  clock.start();
  qint64 last = 0, longestGap = 0;
  bool sawDialog = false;
  QTimer probe;
  probe.setInterval(10);
  QObject::connect(&probe, &QTimer::timeout, [&] {
    const qint64 now = clock.elapsed();
    longestGap = std::max(longestGap, now - last);
    last = now;
    for (QProgressDialog* dialog : window_->findChildren<QProgressDialog*>()) {
      if (!dialog->isVisible()) continue;
      if (!sawDialog) dialog->grab().save(QString(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-opening.png");
      sawDialog = true;
      if (now < 800) continue;
      for (QPushButton* button : dialog->findChildren<QPushButton*>())
        if (button->text().contains("Cancel")) button->click();
    }
  });
  probe.start();
  EXPECT_FALSE(window_->openModel("example:plate-holes-3000"));
  probe.stop();
  EXPECT_TRUE(sawDialog);
  // A frame under a loaded machine can take 0.5 s; blocking for the load (seconds) far more.
  EXPECT_LT(longestGap, 1000) << "the event loop stalled";
  EXPECT_LT(clock.elapsed(), 2000) << "Cancel did not return at once";
  EXPECT_EQ(window_->session()->modelSpec().toStdString(), before);
  EXPECT_EQ(window_->model()->curves().size(), curves);
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("cancelled"));
}

TEST(SaveDialog, ANameWithoutAnExtensionGetsTheChosenFiltersOne) {
  EXPECT_EQ(withFilterSuffix("/tmp/cam-export", "Cubit journal (*.jou)"), "/tmp/cam-export.jou");
  EXPECT_EQ(withFilterSuffix("/tmp/part", "IA Studio projects (*.iaproj)"), "/tmp/part.iaproj");
  EXPECT_EQ(withFilterSuffix("/tmp/m", "CAD (*.step.gz *.brep)"), "/tmp/m.step.gz");
  // A name with its own extension, or no name (the dialog cancelled), is left alone.
  EXPECT_EQ(withFilterSuffix("/tmp/cam.geo", "Cubit journal (*.jou)"), "/tmp/cam.geo");
  EXPECT_EQ(withFilterSuffix("", "Cubit journal (*.jou)"), "");
  EXPECT_EQ(withFilterSuffix("/tmp/x", "All files (*)"), "/tmp/x");
}
