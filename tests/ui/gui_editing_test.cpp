// Editing in the GUI: schemes and vertex types, curve goals and bounds, sweep designation,
// settings files, loop minimums and user rows, and the live re-solve that follows every edit.
#include "gui_fixture.h"
#include "model_scene.h"

using namespace iastudio;
using namespace iastudio::ui;
using namespace guitest;

TEST_F(GuiTest, SelectedSurfaceShowsSchemeVertexTypesLabelsAndRows) {
  // Unswept, so the flank may take any scheme (swept, it must stay mapped: tested below).
  menuAction(*window_, "Clear sweeps")->trigger();
  const Id flank = camFlank(*window_->model());
  ASSERT_NE(flank, 0);
  window_->select(PickedEntity{EntityKind::Surface, flank});
  EXPECT_EQ(window_->view()->scene()->overlayPropCount(), 2u);  // glyphs, arrows
  EXPECT_GT(window_->view()->scene()->labels().count(iastudio::ui::LabelGroup::SurfaceOverlay),
            2u);  // letters and i-j labels
  SurfacePanel* panel = window_->surfacePanel();
  EXPECT_TRUE(panel->isVisible());
  EXPECT_EQ(panel->schemeBox()->currentText(), "automatic (map)");
  EXPECT_EQ(panel->vertexTable()->rowCount(), 4);
  EXPECT_EQ(panel->constraintTable()->rowCount(), 2);  // map: i row and j row
  EXPECT_TRUE(panel->constraintTable()->item(0, 1)->text().startsWith("map-"));

  // The user paves it: the engine recomputes, the table follows.
  choose(panel->schemeBox(), "pave");
  EXPECT_EQ(window_->session()->system().surfaces[flank].scheme, Scheme::Pave);
  EXPECT_EQ(window_->session()->undoStack()->undoText(),
            QString("surface %1 scheme automatic -> pave").arg(flank));
  EXPECT_EQ(panel->constraintTable()->rowCount(), 1);  // even and at least 4
  EXPECT_EQ(panel->constraintTable()->item(0, 1)->text(), "pave-even");

  // A vertex typed as a side leaves three corners: the automatic choice becomes triprimitive.
  choose(panel->schemeBox(), "automatic (user)");
  auto* type = qobject_cast<QComboBox*>(panel->vertexTable()->cellWidget(0, 3));
  ASSERT_NE(type, nullptr);
  choose(type, "side");
  EXPECT_TRUE(window_->session()->undoStack()->undoText().endsWith("type automatic -> side"))
      << window_->session()->undoStack()->undoText().toStdString();
  EXPECT_EQ(window_->session()->system().surfaces[flank].scheme, Scheme::TriPrimitive);
  EXPECT_EQ(panel->constraintTable()->rowCount(), 4);  // even and at least 6, three sides
  EXPECT_TRUE(window_->messages()->latest().isEmpty());
}

TEST_F(GuiTest, AnImpossibleSchemeIsRefusedAndNothingIsLost) {
  Id top = 0;
  for (const Surface& s : window_->model()->surfaces())
    if (s.planar && s.planeNormal.z > 0.5 && s.loops.size() == 2) top = s.id;
  window_->select(PickedEntity{EntityKind::Surface, top});
  const Settings before = window_->session()->settings();
  choose(window_->surfacePanel()->schemeBox(), "map");
  EXPECT_TRUE(
      window_->messages()->latest().contains(QString("surface %1: 2 loops, cannot map").arg(top)))
      << window_->messages()->latest().toStdString();
  EXPECT_EQ(settingsToJson(window_->session()->settings()), settingsToJson(before));
  EXPECT_EQ(window_->surfacePanel()->schemeBox()->currentIndex(), 0);  // back to automatic
  // The example opened with its sweep: a linking flank cannot be paved.
  const Id flank = camFlank(*window_->model());
  window_->select(PickedEntity{EntityKind::Surface, flank});
  EXPECT_EQ(window_->surfacePanel()->sweepRole()->text(),
            "linking surface of volume 1: linking set 1 (outer shell)");
  choose(window_->surfacePanel()->schemeBox(), "pave");
  EXPECT_TRUE(window_->messages()->latest().contains(
      QString("volume 1: linking surface %1 must be mapped or submapped").arg(flank)))
      << window_->messages()->latest().toStdString();
  EXPECT_EQ(window_->session()->system().surfaces[flank].scheme, Scheme::Map);
}

TEST_F(GuiTest, CurvePanelEditsGoalFirmnessAndBounds) {
  window_->select(PickedEntity{EntityKind::Curve, 3});
  CurvePanel* panel = window_->curvePanel();
  ASSERT_TRUE(panel->isVisible());
  panel->intervalsBox()->setValue(8);
  emit panel->intervalsBox()->editingFinished();
  choose(panel->firmnessBox(), "hard");
  const CurveGoal& goal = window_->session()->system().curves[3];
  EXPECT_EQ(goal.firmness, Firmness::Hard);
  EXPECT_DOUBLE_EQ(goal.goal, 8);
  EXPECT_EQ(goal.lo, 8);
  EXPECT_TRUE(panel->goalLabel()->text().startsWith("8 (hard"));

  // Crossed bounds are refused with the curve named; the hard 8 stays.
  choose(panel->firmnessBox(), "default");
  panel->loBox()->setValue(5);
  panel->hiBox()->setValue(3);
  emit panel->hiBox()->editingFinished();
  EXPECT_EQ(window_->messages()->latest(), "curve 3: lower bound 5 exceeds upper bound 3");
  EXPECT_EQ(window_->session()->settings().curves.at(3).hi, std::nullopt);
}

TEST_F(GuiTest, ACurveEditIsNamedByWhatChangedAndMarksTheWindowModifiedUntilSaved) {
  EXPECT_TRUE(window_->windowTitle().endsWith("[*]"));
  EXPECT_FALSE(window_->isWindowModified());
  window_->select(PickedEntity{EntityKind::Curve, 3});
  CurvePanel* panel = window_->curvePanel();
  const double goal = window_->session()->system().curves[3].goal;
  panel->intervalsBox()->setValue(8);
  emit panel->intervalsBox()->editingFinished();
  QUndoStack* undo = window_->session()->undoStack();
  EXPECT_EQ(undo->undoText(), QString("curve 3 goal %1 -> 8").arg(goal, 0, 'g', 5));
  EXPECT_TRUE(window_->isWindowModified());
  choose(panel->firmnessBox(), "hard");
  EXPECT_EQ(undo->undoText(), "curve 3 firmness default -> hard");
  panel->loBox()->setValue(2);
  emit panel->loBox()->editingFinished();
  // A hard count fixes both bounds; the lower bound edit is named as the user made it.
  EXPECT_EQ(undo->undoText(), "curve 3 lower bound 1 -> 2");
  // Saved: clean; undo makes it modified again.
  QTemporaryDir dir;
  ASSERT_TRUE(window_->saveProject(dir.filePath("cam.iaproj")));
  EXPECT_FALSE(window_->isWindowModified());
  undo->undo();
  EXPECT_TRUE(window_->isWindowModified());
}

TEST_F(GuiTest, SweepShowsLinkingSetsPathsAndRowsAndARowHighlightsItsCurves) {
  QAction* sweep = menuAction(*window_, "Sweep along -z");
  ASSERT_NE(sweep, nullptr);
  sweep->trigger();
  const ConstraintSystem& system = window_->session()->system();
  ASSERT_EQ(system.sweeps.size(), 1u);
  EXPECT_EQ(system.sweeps[0].linkingSets.size(), 3u);
  EXPECT_GE(window_->view()->scene()->sweepPropCount(), 5u);  // spheres, ties, tubes, legend
  EXPECT_EQ(window_->view()->scene()->labels().count(iastudio::ui::LabelGroup::SweepMarkers),
            3u);  // "source 1", "source 2" (the boss top), "target 3"
  ConstraintsPanel* panel = window_->constraintsPanel();
  EXPECT_EQ(panel->table()->rowCount(), static_cast<int>(system.rows.size()));
  EXPECT_TRUE(panel->summary()->text().contains("independent"));
  // The Figure 7 row (the one volume row the reduction keeps): its three curves drawn thick.
  const ConstraintRow* kept = nullptr;
  for (const ConstraintRow& r : system.rows)
    if (r.origin.kind == RowKind::SweepPath &&
        std::count(system.reduction.independent.begin(), system.reduction.independent.end(), r.id))
      kept = &r;
  ASSERT_NE(kept, nullptr);
  panel->selectRow(kept->id);
  std::vector<Id> curves;
  for (const Term& t : kept->terms) curves.push_back(t.curve);
  EXPECT_EQ(window_->view()->scene()->emphasizedCurves(), curves);
  EXPECT_EQ(curves.size(), 3u);
}

TEST_F(GuiTest, SourcesAndTargetsAreDesignatedByPicking) {
  ASSERT_TRUE(window_->openModel("example:through-hole-block"));
  window_->view()->grabFramebuffer();
  const Model& m = *window_->model();
  Id top = 0, bottom = 0, front = 0;
  for (const Surface& f : m.surfaces()) {
    if (f.planar && f.planeNormal.z > 0.5) top = f.id;
    if (f.planar && f.planeNormal.z < -0.5) bottom = f.id;
    if (f.planar && f.planeNormal.y < -0.5) front = f.id;
  }
  ASSERT_EQ(window_->session()->system().sweeps.size(), 1u);  // an example opens with its sweep
  menuAction(*window_, "Clear sweeps")->trigger();
  EXPECT_TRUE(window_->session()->system().sweeps.empty());
  window_->setDesignating(true);
  // Click the top near a corner, away from the hole: it becomes the draft's source.
  QTest::mouseClick(window_->view(), Qt::LeftButton, Qt::NoModifier,
                    window_->view()->projectToWidget({0.4, 0.4, 2}));
  ASSERT_EQ(window_->sweepDraft().at(1).sources, std::vector<Id>{top});
  EXPECT_TRUE(window_->session()->system().sweeps.empty());  // no target yet: nothing applied
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("pick a target"));
  // A target that shares a curve with the source is refused; the draft stays for the next pick.
  window_->toggleSweepRole(front, true);
  EXPECT_TRUE(window_->messages()->latest().contains("share curve"))
      << window_->messages()->latest().toStdString();
  EXPECT_TRUE(window_->session()->system().sweeps.empty());
  window_->toggleSweepRole(front, true);   // unpick it
  window_->toggleSweepRole(bottom, true);  // the bottom: accepted
  ASSERT_EQ(window_->session()->system().sweeps.size(), 1u);
  EXPECT_EQ(window_->session()->system().sweeps[0].spec.sources, std::vector<Id>{top});
  EXPECT_EQ(window_->session()->system().sweeps[0].spec.targets, std::vector<Id>{bottom});
  EXPECT_EQ(window_->session()->settings().sweeps.at(1).targets, std::vector<Id>{bottom});
}

TEST_F(GuiTest, SettingsFilesAreSharedWithTheCli) {
  // The CLI's settings file: a hard count, a loop minimum and a user row on the cam shaft.
  const std::string path = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-settings.json";
  {
    std::ofstream out(path);
    out << R"({"format": "iastudio-settings/1", "curves": {"1": {"intervals": 6, "firmness": "hard"}},
               "surfaces": {"5": {"loop_min": 30}}, "constraints": ["c2 >= c3 + 1"]})";
  }
  ASSERT_TRUE(window_->loadSettings(QString::fromStdString(path)));
  const ConstraintSystem& system = window_->session()->system();
  EXPECT_EQ(system.curves[1].firmness, Firmness::Hard);
  EXPECT_EQ(system.rows.back().text, "user constraint 1: curve 2 >= curve 3 + 1");
  // The file replaces the settings as a whole (as --settings does): it names no sweep.
  EXPECT_TRUE(window_->session()->settings().sweeps.empty());
  // Saved and read back: the same settings.
  const std::string saved = std::string(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-settings-saved.json";
  ASSERT_TRUE(window_->saveSettings(QString::fromStdString(saved)));
  EXPECT_EQ(settingsToJson(readSettingsFile(saved)),
            settingsToJson(window_->session()->settings()));
  // A bad file is reported and changes nothing.
  {
    std::ofstream out(path);
    out << R"({"curves": {"1": {"lo": 9, "hi": 2}}})";
  }
  EXPECT_FALSE(window_->loadSettings(QString::fromStdString(path)));
  EXPECT_EQ(window_->messages()->latest(), "curve 1: lower bound 9 exceeds upper bound 2");
  EXPECT_EQ(window_->session()->system().curves[1].firmness, Firmness::Hard);
  EXPECT_FALSE(window_->saveSettings("/nonexistent-dir/s.json"));
  EXPECT_TRUE(window_->messages()->latest().startsWith(
      "/nonexistent-dir/s.json: cannot write the settings"));
}

TEST_F(GuiTest, IntervalsFollowEditsLiveAndAnInfeasibleEditIsExplained) {
  const ModelSolution& first = waitForSolution(*window_);
  ASSERT_EQ(first.result.status, SolveStatus::Optimal);
  // Node marks and a count for every curve (the counts in the scene's label layer).
  EXPECT_EQ(window_->view()->scene()->intervalPropCount(), 1u);
  EXPECT_EQ(window_->view()->scene()->intervalLabelCount(), window_->model()->curves().size());
  for (const ConstraintRow& r : window_->session()->system().rows)
    EXPECT_TRUE(r.satisfiedBy(first.result.x)) << r.text;
  const long before = first.result.x[2];
  // Three quick edits: only the newest is answered.
  int answers = 0;
  QObject::connect(window_->solveRunner(), &SolveRunner::solved, [&] { ++answers; });
  for (double goal : {2.0 * before, 3.0 * before, 4.0 * before}) {
    Settings s = window_->session()->settings();
    s.curves[3].intervals = goal;
    ASSERT_TRUE(window_->applySettings("Edit curve 3", s));
  }
  const ModelSolution& edited = waitForSolution(*window_);
  EXPECT_EQ(answers, 1);
  EXPECT_GT(edited.result.x[2], before);  // pulled towards its new goal (its rows hold others back)
  // Incremental: the edited curve's part is solved again, the untouched parts are reused.
  EXPECT_GT(edited.result.components, 1);
  EXPECT_EQ(edited.result.componentsReused, edited.result.components - 1);
  std::cout << "re-solve after a goal edit: " << edited.result.componentsReused << " of "
            << edited.result.components << " parts reused\n";
  window_->select(PickedEntity{EntityKind::Curve, 3});
  EXPECT_EQ(window_->curvePanel()->intervalsLabel()->text(),
            QString("%1 intervals").arg(edited.result.x[2]));
  EXPECT_TRUE(window_->statusBar()->currentMessage().startsWith("solved in"))
      << window_->statusBar()->currentMessage().toStdString();
  // Bounds that the rows cannot meet: no intervals, the reason, the curves drawn thick.
  Settings s = window_->session()->settings();
  s.curves[3] = {};
  s.curves[3].hi = 1;
  s.curves[1].lo = 50;
  ASSERT_TRUE(window_->applySettings("Bound curves 1 and 3", s));
  const ModelSolution& none = waitForSolution(*window_);
  EXPECT_EQ(none.result.status, SolveStatus::Infeasible);
  EXPECT_TRUE(window_->messages()->latest().contains("no intervals: infeasible"))
      << window_->messages()->latest().toStdString();
  EXPECT_TRUE(window_->messages()->latest().contains("curve 3 bounds [1, 1]"))
      << window_->messages()->latest().toStdString();
  EXPECT_FALSE(window_->view()->scene()->emphasizedCurves().empty());
  // The last good intervals stay on screen, grey, and the status bar says so.
  EXPECT_EQ(window_->view()->scene()->intervalLabelCount(), window_->model()->curves().size());
  EXPECT_TRUE(window_->view()->scene()->intervalsStale());
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("shown in grey"))
      << window_->statusBar()->currentMessage().toStdString();
  // The Messages tab comes to the front, the curve panel says why there is no count, and
  // double-clicking the explanation selects the first entity it names.
  EXPECT_TRUE(window_->messages()->isVisible());
  EXPECT_EQ(window_->messages()->latestSeverity(), MessagePanel::Severity::Error);
  EXPECT_EQ(window_->curvePanel()->intervalsLabel()->text(),
            "no intervals: infeasible (see Messages)");
  const auto named = firstNamedEntity(window_->messages()->latest());
  ASSERT_TRUE(named.has_value());
  QListWidgetItem* item = window_->messages()->item(0);
  emit window_->messages()->itemDoubleClicked(item);
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(window_->selection()->kind, named->kind);
  EXPECT_EQ(window_->selection()->id, named->id);
  // Under the list the explanation reads in full, each entity it names a link selecting it.
  MessageDetail* detail = window_->messageDetail();
  EXPECT_TRUE(detail->toPlainText().contains("curve 3 bounds [1, 1]"))
      << detail->toPlainText().toStdString();
  window_->grab().save(QString(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-infeasible.png");  // docs
  ASSERT_GE(detail->links().size(), 2u);
  EXPECT_EQ(detail->links().front().id, named->id);
  for (const PickedEntity& e : detail->links()) {
    emit detail->anchorClicked(QUrl(
        QString("entity:%1/%2").arg(e.kind == EntityKind::Curve ? "curve" : "surface").arg(e.id)));
    ASSERT_TRUE(window_->selection().has_value());
    EXPECT_EQ(window_->selection()->kind, e.kind);
    EXPECT_EQ(window_->selection()->id, e.id);
  }
  // Undone, the model solves again and its intervals are fresh.
  window_->session()->undoStack()->undo();
  const ModelSolution& again = waitForSolution(*window_);
  ASSERT_FALSE(again.result.x.empty());
  EXPECT_FALSE(window_->view()->scene()->intervalsStale());
}

TEST(MessageDetail, EveryNamedEntityIsALinkAndTheRestIsEscapedText) {
  std::vector<PickedEntity> linked;
  const QString html = linkedEntitiesHtml(
      "curve 3 + curve 12 <= 4\nsurface 7 of volume 1; curve 0, subcurve 5, "
      "curve 99999999999",
      &linked);
  ASSERT_EQ(linked.size(), 4u);
  EXPECT_EQ(linked[1].kind, EntityKind::Curve);
  EXPECT_EQ(linked[1].id, 12);
  EXPECT_EQ(linked[2].kind, EntityKind::Surface);
  EXPECT_EQ(linked[3].kind, EntityKind::Volume);
  EXPECT_TRUE(html.contains("<a href=\"entity:curve/12\">curve 12</a>")) << html.toStdString();
  EXPECT_TRUE(html.contains("&lt;= 4<br>")) << html.toStdString();
  EXPECT_FALSE(html.contains("entity:curve/0")) << html.toStdString();
  EXPECT_FALSE(html.contains("99999999999\"")) << html.toStdString();
  ASSERT_TRUE(entityOfLink(QUrl("entity:surface/7")).has_value());
  EXPECT_EQ(entityOfLink(QUrl("entity:surface/7"))->id, 7);
  EXPECT_FALSE(entityOfLink(QUrl("https://example.com/curve/3")).has_value());
  EXPECT_FALSE(entityOfLink(QUrl("entity:curve/-2")).has_value());
}

TEST(MessagePanel, TheFirstNamedEntityOfAMessageIsFound) {
  const auto e = firstNamedEntity("volume 2: linking surface 13 must be mapped");
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->kind, EntityKind::Volume);
  EXPECT_EQ(e->id, 2);
  EXPECT_EQ(firstNamedEntity("bounds of curve 12 [1, 1]")->id, 12);
  EXPECT_FALSE(firstNamedEntity("no intervals: infeasible").has_value());
  EXPECT_FALSE(firstNamedEntity("subcurve 3").has_value());
}

TEST_F(GuiTest, LoopMinimumsAndUserConstraintsAreUndoableEdits) {
  QUndoStack* stack = window_->session()->undoStack();
  const Id top = camTop();
  ASSERT_NE(top, 0);
  window_->select(PickedEntity{EntityKind::Surface, top});
  QSpinBox* loopMin = window_->surfacePanel()->loopMinimumBox();
  EXPECT_EQ(loopMin->value(), 0);
  loopMin->setValue(30);
  emit loopMin->editingFinished();
  EXPECT_EQ(window_->session()->settings().surfaces.at(top).loopMin, 30);
  EXPECT_EQ(stack->undoText(), QString("surface %1 loop minimum none -> 30").arg(top));
  int loopRows = 0;
  for (const ConstraintRow& r : window_->session()->system().rows)
    loopRows += r.origin.kind == RowKind::LoopMin && r.origin.entity == top;
  EXPECT_EQ(loopRows, 2);  // the cam outline and the bore
  const std::vector<long> x = waitForSolution(*window_).result.x;
  for (Id loop : window_->model()->surface(top).loops) {
    long sum = 0;
    for (const CurveUse& u : window_->model()->loop(loop).uses)
      sum += x[static_cast<size_t>(u.curve - 1)];
    EXPECT_GE(sum, 30) << "loop " << loop;
  }

  // A user row: typed, added, solved with; a bad one is refused and its text kept for fixing.
  ConstraintsPanel* panel = window_->constraintsPanel();
  panel->newConstraint()->setText("c2 >= c3 + 3");
  panel->addButton()->click();
  EXPECT_EQ(window_->session()->settings().constraints, std::vector<std::string>{"c2 >= c3 + 3"});
  EXPECT_EQ(stack->undoText(), "Add user constraint 'c2 >= c3 + 3'");
  EXPECT_TRUE(panel->newConstraint()->text().isEmpty());
  const std::vector<long> y = waitForSolution(*window_).result.x;
  EXPECT_GE(y[1], y[2] + 3);
  panel->newConstraint()->setText("c2 + c99 = 4");
  panel->addButton()->click();
  EXPECT_TRUE(window_->messages()->latest().contains("curve 99 does not exist"))
      << window_->messages()->latest().toStdString();
  EXPECT_EQ(window_->session()->settings().constraints.size(), 1u);
  EXPECT_EQ(panel->newConstraint()->text(), "c2 + c99 = 4");

  // Removing needs a user row selected.
  QTableWidget* table = panel->table();
  int userRow = -1;
  for (int i = 0; i < table->rowCount(); ++i)
    if (table->item(i, 1)->text() == "user") userRow = i;
  ASSERT_GE(userRow, 0);
  table->selectRow(userRow == 0 ? 1 : 0);
  EXPECT_FALSE(panel->removeButton()->isEnabled());
  table->selectRow(userRow);
  ASSERT_TRUE(panel->removeButton()->isEnabled());
  panel->removeButton()->click();
  EXPECT_TRUE(window_->session()->settings().constraints.empty());
  EXPECT_EQ(stack->undoText(), "Remove user constraint 1 'c2 >= c3 + 3'");

  stack->undo();  // the row is back
  EXPECT_EQ(window_->session()->settings().constraints.size(), 1u);
  stack->undo();
  stack->undo();  // and the loop minimum gone
  EXPECT_TRUE(window_->session()->settings().constraints.empty());
  EXPECT_FALSE(window_->session()->settings().surfaces.count(top) &&
               window_->session()->settings().surfaces.at(top).loopMin);
  window_->select(PickedEntity{EntityKind::Surface, top});
  EXPECT_EQ(window_->surfacePanel()->loopMinimumBox()->value(), 0);
}

TEST_F(GuiTest, AnEditThatChangesNothingMakesNoUndoEntry) {
  // A spin box reports Return and then the focus leaving it: the second report is the same
  // settings and must not become a second "Edit curve 3".
  Settings s = window_->session()->settings();
  s.curves[3].intervals = 7;
  ASSERT_TRUE(window_->applySettings("Edit curve 3", s));
  ASSERT_TRUE(window_->applySettings("Edit curve 3", s));
  QUndoStack* stack = window_->session()->undoStack();
  EXPECT_EQ(stack->count(), 1);
  menuAction(*window_, "&Undo")->trigger();
  EXPECT_EQ(window_->session()->settings().curves.count(3), 0u);
}

TEST_F(GuiTest, AnEditMakesANewSystemAndLeavesTheOneOthersHoldIntact) {
  // The view, the panels and a running solve share the session's model and system: an edit
  // must replace the system, never change the one they hold, and never copy the model.
  const std::shared_ptr<const Model> model = window_->session()->sharedModel();
  const std::shared_ptr<const ConstraintSystem> before = window_->session()->sharedSystem();
  const double goal = before->curves[3].goal;
  Settings s = window_->session()->settings();
  s.curves[3].intervals = goal * 3;
  ASSERT_TRUE(window_->applySettings("Edit curve 3", s));
  EXPECT_NE(window_->session()->sharedSystem(), before);
  EXPECT_DOUBLE_EQ(before->curves[3].goal, goal);
  EXPECT_DOUBLE_EQ(window_->session()->system().curves[3].goal, goal * 3);
  EXPECT_EQ(window_->session()->sharedModel(), model);
  EXPECT_EQ(window_->view()->scene()->model(), model.get());
  // Undo builds the old settings' system again as a new object, equal to the old one.
  menuAction(*window_, "&Undo")->trigger();
  EXPECT_DOUBLE_EQ(window_->session()->system().curves[3].goal, goal);
  EXPECT_EQ(window_->session()->system().rows.size(), before->rows.size());
}

TEST_F(GuiTest, ARunningSolveShowsItsTimeAndCancelKeepsItsBestPointSoFar) {
  // Two knapsack-like user rows over hole circles make a solve of a second or more (the exact
  // search cannot prove it; rows of two-digit primes are proved optimal in 0.05 s since counted
  // levels): the status bar counts it, Cancel stops it, its best point so far is shown with what
  // it means, and the window handled events all the while.
  ASSERT_TRUE(window_->openModel("example:plate-holes-16"));
  waitForSolution(*window_);
  Settings s = window_->session()->settings();
  s.constraints = {
      "997 c13 + 991 c16 + 983 c19 + 977 c22 + 971 c25 + 967 c28 + 953 c31 + 947 c34 + "
      "941 c37 + 937 c40 = 1000003",
      "991 c43 + 887 c46 + 857 c49 + 773 c52 + 743 c55 = 300007 + c58"};
  ASSERT_FALSE(window_->session()->edit("Knapsack rows", s).has_value());
  SolveIndicator* indicator = window_->solveIndicator();
  QElapsedTimer clock;
  clock.start();
  qint64 last = 0, longestGap = 0;
  while (!indicator->cancelButton()->isVisible() && clock.elapsed() < 10000) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    longestGap = std::max(longestGap, clock.elapsed() - last);
    last = clock.elapsed();
  }
  ASSERT_TRUE(indicator->cancelButton()->isVisible()) << "no Cancel while solving";
  EXPECT_TRUE(indicator->text().startsWith("solving... ")) << indicator->text().toStdString();
  // The intervals on screen answer the settings before the edit: grey while it solves (its
  // timer and the Cancel button's are 0.2 s each: on a loaded machine either fires first).
  for (const qint64 shown = clock.elapsed();
       !window_->view()->scene()->intervalsStale() && clock.elapsed() - shown < 2000;)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  EXPECT_GT(window_->view()->scene()->intervalLabelCount(), 10u);
  EXPECT_TRUE(window_->view()->scene()->intervalsStale());
  window_->grab().save(QString(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-solving.png");  // for the docs
  QTest::mouseClick(indicator->cancelButton(), Qt::LeftButton);
  const qint64 cancelledAt = clock.elapsed();
  const ModelSolution& solution = waitForSolution(*window_);
  EXPECT_LT(clock.elapsed() - cancelledAt, 1000) << "Cancel did not stop the solve at once";
  // A frame on llvmpipe under a loaded CI machine can take 0.5 s; blocking for the solve (2.6 s)
  // would be far more.
  EXPECT_LT(longestGap, 1000) << "the event loop stalled while solving";
  EXPECT_TRUE(solution.result.interrupted);
  EXPECT_FALSE(solution.result.x.empty());
  EXPECT_FALSE(window_->view()->scene()->intervalsStale());  // the best point so far, in blue
  EXPECT_TRUE(indicator->text().startsWith("stopped by Cancel after"))
      << indicator->text().toStdString();
  ASSERT_TRUE(indicator->continueButton()->isVisible());
  EXPECT_EQ(indicator->continueButton()->text(), "Solve again");
  QTest::mouseClick(indicator->continueButton(), Qt::LeftButton);
  EXPECT_TRUE(window_->solveRunner()->busy());
  // Left to finish, the solve ends early without a proof: said so, and no button (more time
  // would give the same answer).
  // (On this machine type it ends feasible, not proved; were it proved, nothing is said.)
  const ModelSolution& whole = waitForSolution(*window_);
  EXPECT_FALSE(whole.result.interrupted);
  if (whole.result.status == SolveStatus::Feasible) {
    EXPECT_TRUE(indicator->text().startsWith("solved in ")) << indicator->text().toStdString();
    EXPECT_TRUE(indicator->text().endsWith("not proved optimal"))
        << indicator->text().toStdString();
  } else {
    EXPECT_EQ(whole.result.status, SolveStatus::Optimal);
    EXPECT_TRUE(indicator->text().isEmpty());
  }
  EXPECT_FALSE(indicator->continueButton()->isVisible());
}

TEST_F(GuiTest, SizesAtEveryLevelAreUndoableEditsTheGoalsFollow) {
  // The cam shaft: a default size, then a smaller size on one surface, then a closed-curve
  // minimum; each is one undo step and the goals follow the engine's precedence.
  const Model& model = *window_->model();
  QUndoStack* undo = window_->session()->undoStack();
  const int before = undo->count();
  ASSERT_TRUE(window_->setSize(std::nullopt, 0.5));
  EXPECT_EQ(undo->undoText(), "default size none -> 0.5");
  const Id flank = camFlank(model);
  const Id edge = surfaceCurves(model, model.surface(flank)).front();
  const double length = model.curve(edge).length;
  EXPECT_NEAR(window_->session()->system().curves[edge].goal, std::max(1.0, length / 0.5), 1e-9);
  ASSERT_TRUE(window_->setSize(PickedEntity{EntityKind::Surface, flank}, 0.25));
  EXPECT_NEAR(window_->session()->system().curves[edge].goal, std::max(1.0, length / 0.25), 1e-9);
  EXPECT_EQ(undo->undoText(), QString("surface %1 size inherited -> 0.25").arg(flank));
  ASSERT_TRUE(window_->setClosedCurveMinimum(8));
  EXPECT_EQ(undo->undoText(), "closed curve minimum 3 -> 8");
  int closed = 0;
  for (const Curve& c : model.curves()) {
    if (!c.closed) continue;
    ++closed;
    EXPECT_GE(window_->session()->system().curves[c.id].lo, 8) << "curve " << c.id;
  }
  EXPECT_GT(closed, 0);
  EXPECT_EQ(undo->count(), before + 3);
  EXPECT_FALSE(window_->setSize(std::nullopt, -1));  // refused by the engine, nothing changes
  EXPECT_EQ(undo->count(), before + 3);
  undo->undo();
  undo->undo();
  EXPECT_NEAR(window_->session()->system().curves[edge].goal, std::max(1.0, length / 0.5), 1e-9);
}

TEST_F(GuiTest, CtrlZInAFieldTakesBackTheLastEditOnceTheFieldHasNothingOfItsOwnToUndo) {
  // Shortcuts reach the actions of the active window only.
  window_->show();
  window_->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
  window_->select(PickedEntity{EntityKind::Curve, 3});
  CurvePanel* panel = window_->curvePanel();
  QDoubleSpinBox* box = panel->intervalsBox();
  box->setFocus();
  box->selectAll();
  QTest::keyClicks(box, "9");
  QTest::keyClick(box, Qt::Key_Return);
  QUndoStack* undo = window_->session()->undoStack();
  ASSERT_TRUE(undo->undoText().endsWith("-> 9")) << undo->undoText().toStdString();
  const int committed = undo->index();
  // Typing, then Ctrl+Z: the field takes back its own typing first, the edit stays.
  QTest::keyClicks(box, "7");
  QTest::keyClick(box, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(undo->index(), committed);
  // With nothing typed, Ctrl+Z in the field is the window's Undo: the goal edit goes.
  QTest::keyClick(box, Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(undo->index(), committed - 1);
  EXPECT_FALSE(window_->session()->settings().curves.count(3) &&
               window_->session()->settings().curves.at(3).intervals == 9.0);
  // And Ctrl+Shift+Z (Redo) brings it back.
  QTest::keyClick(box, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(undo->index(), committed);
}
