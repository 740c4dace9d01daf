#pragma once
// What the GUI tests share: a main window on the cam shaft under Xvfb, and the few gestures and
// waits the tests repeat (picking in a combo box, finding a menu action, waiting for a solve).

#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEvent>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QTreeWidgetItem>
#include <QUndoStack>
#include <QUrl>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "constraints_panel.h"
#include "curve_panel.h"
#include "curve_table.h"
#include "iastudio/examples.h"
#include "iastudio/model_io.h"
#include "iastudio/project.h"
#include "iastudio/ratio.h"
#include "image_compare.h"
#include "main_window.h"
#include "message_detail.h"
#include "message_panel.h"
#include "model_session.h"
#include "model_tree.h"
#include "properties_panel.h"
#include "solve_indicator.h"
#include "solve_runner.h"
#include "surface_panel.h"
#include "vtk_surface_format.h"
#include "vtk_view_widget.h"

namespace guitest {

class GuiTest : public ::testing::Test {
 protected:
  void SetUp() override;
  /// Surface of the cam top: planar, facing +z, two loops, four curves outside.
  [[nodiscard]] iastudio::Id camTop() const;
  /// Where the view draws the cam top farthest out on its nose (never hidden by the cylinder).
  [[nodiscard]] QPoint onCamTop() const;

  std::unique_ptr<iastudio::ui::MainWindow> window_;
  QStringList errors_;
};

/// The menu action whose text starts with `text`, or null.
QAction* menuAction(QMainWindow& window, const QString& text);
/// The first mapped flank of the cam (a planar side face).
iastudio::Id camFlank(const iastudio::Model& model);
/// Picks an entry of a combo box as a user would (activated is what the panels listen to).
void choose(QComboBox* box, const QString& text);
/// Waits until the newest requested solve has been delivered.
const iastudio::ModelSolution& waitForSolution(iastudio::ui::MainWindow& window);
/// Where the GUI tests' image comparisons write their difference images: a folder of their own,
/// so that a render test comparing against the same baseline at the same time is not raced.
std::string comparisonDir();
/// Everything the engine derived, as text: equal texts mean the same problem for the solver.
std::string systemText(const iastudio::ConstraintSystem& s);

/// Counts the paint events of the widget it is installed on (installEventFilter).
struct PaintCounter : QObject {
  int paints = 0;
  bool eventFilter(QObject*, QEvent* e) override {
    paints += e->type() == QEvent::Paint;
    return false;
  }
};

}  // namespace guitest
