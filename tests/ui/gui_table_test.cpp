// The curve and constraints tables: sorting, filtering, selection both ways and bulk edits.
#include "gui_fixture.h"
#include "model_scene.h"

using namespace iastudio;
using namespace iastudio::ui;
using namespace guitest;

TEST_F(GuiTest, TheCurveTableSortsFiltersFollowsTheSelectionAndEditsCurvesInBulk) {
  const ModelSolution& solution = waitForSolution(*window_);
  CurveTable* table = window_->curveTable();
  const Model& model = *window_->model();
  ASSERT_EQ(table->shownCurves().size(), model.curves().size());
  // Sorted by f, largest first: the first row is the curve holding the status bar's max f.
  table->view()->sortByColumn(CurveTable::F, Qt::DescendingOrder);
  const Id worst = table->shownCurves().front();
  window_->findChild<QDockWidget*>("curvesDock")->raise();
  QApplication::processEvents();
  window_->grab().save(QString(IASTUDIO_TEST_OUTPUT_DIR) + "/gui-curve-table.png");  // docs
  const CurveGoal& goal = window_->session()->system().curves[worst];
  EXPECT_DOUBLE_EQ(goalRatio(goal.goal, solution.result.x[static_cast<size_t>(worst - 1)]),
                   solution.result.ratios.front());
  // A condition keeps exactly the curves it holds for, computed here independently.
  table->filter()->setText("f > 1.1");
  size_t above = 0;
  for (const CurveGoal& g : window_->session()->system().curves)
    if (goalRatio(g.goal, solution.result.x[static_cast<size_t>(g.curve - 1)]) > 1.1) ++above;
  EXPECT_EQ(table->shownCurves().size(), above);
  table->filter()->setText("bogus > 2");
  EXPECT_EQ(table->shownCurves().size(), model.curves().size());  // the bad condition is ignored
  table->filter()->clear();
  // The view's selection shows in the table, and the table's in the view.
  window_->select(PickedEntity{EntityKind::Curve, 5});
  EXPECT_EQ(table->selectedCurves(), std::vector<Id>{5});
  table->view()->sortByColumn(CurveTable::Id, Qt::AscendingOrder);
  table->view()->selectionModel()->select(
      QItemSelection(table->view()->model()->index(1, 0), table->view()->model()->index(2, 0)),
      QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  EXPECT_EQ(table->selectedCurves(), (std::vector<Id>{2, 3}));
  ASSERT_TRUE(window_->selection().has_value());
  EXPECT_EQ(window_->selection()->id, 2);
  // A bulk goal is one undoable step for both curves; undo takes both back.
  QUndoStack* undo = window_->session()->undoStack();
  const int before = undo->count();
  table->goalBox()->setValue(7);
  table->setGoalButton()->click();
  EXPECT_EQ(undo->count(), before + 1);
  EXPECT_EQ(undo->undoText(), "Set goal 7 on 2 curves");
  for (Id c : {2, 3}) EXPECT_EQ(window_->session()->settings().curves.at(c).intervals, 7.0);
  undo->undo();
  EXPECT_EQ(window_->session()->settings().curves.count(2), 0u);
  // Fix at the assigned count, then "Fixed only" shows just those two; clear removes them.
  const ModelSolution& solved = waitForSolution(*window_);
  table->fixButton()->click();
  for (Id c : {2, 3}) {
    const CurveSettings& cs = window_->session()->settings().curves.at(c);
    EXPECT_EQ(cs.firmness, Firmness::Hard);
    EXPECT_EQ(cs.intervals, static_cast<double>(solved.result.x[static_cast<size_t>(c - 1)]));
  }
  table->fixedOnly()->setChecked(true);
  EXPECT_EQ(table->shownCurves(), (std::vector<Id>{2, 3}));
  table->view()->selectAll();
  table->clearButton()->click();
  EXPECT_TRUE(window_->session()->settings().curves.empty());
  EXPECT_TRUE(table->shownCurves().empty());
  table->fixedOnly()->setChecked(false);
}

TEST(CurveFilter, ConditionsAndWordsAreParsedAndUnknownColumnsNamed) {
  const CurveFilterSpec spec = parseCurveFilter("f > 1.5, goal >= 3 pave and x!=2");
  ASSERT_EQ(spec.conditions.size(), 3u);
  EXPECT_EQ(spec.conditions[0].column, CurveTable::F);
  EXPECT_EQ(spec.conditions[0].op, ">");
  EXPECT_DOUBLE_EQ(spec.conditions[0].value, 1.5);
  EXPECT_EQ(spec.conditions[1].column, CurveTable::Goal);
  EXPECT_EQ(spec.conditions[2].column, CurveTable::Assigned);
  EXPECT_EQ(spec.conditions[2].op, "!=");
  EXPECT_EQ(spec.words, QStringList{"pave"});
  EXPECT_TRUE(spec.error.isEmpty());
  EXPECT_TRUE(parseCurveFilter("size < 3").error.contains("unknown column 'size'"));
}

TEST_F(GuiTest, TheConstraintsTableSortsByIdAsANumberAndKeepsItsOrderAcrossEdits) {
  QTableWidget* table = window_->constraintsPanel()->table();
  const int rows = table->rowCount();
  ASSERT_GT(rows, 10);
  table->sortByColumn(0, Qt::DescendingOrder);
  EXPECT_EQ(table->item(0, 0)->text().toInt(), rows);  // 10 after 9, not "9" after "10"
  EXPECT_EQ(table->item(rows - 1, 0)->text().toInt(), 1);
  // An edit rebuilds the table in the order the user chose; a row is still found by its id.
  Settings s = window_->session()->settings();
  s.curves[1].intervals = 9;
  ASSERT_TRUE(window_->applySettings("goal", s));
  EXPECT_EQ(table->item(0, 0)->text().toInt(), table->rowCount());
  window_->constraintsPanel()->selectRow(3);
  ASSERT_FALSE(table->selectedItems().isEmpty());
  EXPECT_EQ(table->item(table->selectedItems().front()->row(), 0)->text().toInt(), 3);
}
