// The Help menu (Xvfb, real widgets): the shortcuts page lists the shortcuts the menus really
// have, the view guide and About open beside the model; every field of the panels has a tooltip.

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QDialog>
#include <QTextBrowser>

#include "gui_fixture.h"

using namespace iastudio;
using namespace iastudio::ui;
using namespace guitest;

namespace {
QString pageText(QMainWindow& window, const char* dialog) {
  auto* d = window.findChild<QDialog*>(dialog);
  if (!d || !d->isVisible()) return {};
  return d->findChild<QTextBrowser*>()->toPlainText();
}
}  // namespace

TEST_F(GuiTest, TheHelpMenuListsTheRealShortcutsAndExplainsTheViews) {
  QAction* keys = menuAction(*window_, "&Keyboard shortcuts");
  ASSERT_NE(keys, nullptr);
  EXPECT_EQ(keys->shortcut(), QKeySequence(QKeySequence::HelpContents));
  keys->trigger();
  const QString shortcuts = pageText(*window_, "shortcutsDialog");
  // Every action with a shortcut is listed with its keys, read from the menus.
  for (const char* text : {"&Transparent surfaces", "&Top", "&Open"}) {
    QAction* action = menuAction(*window_, text);
    ASSERT_NE(action, nullptr) << text;
    ASSERT_FALSE(action->shortcut().isEmpty()) << text;
    EXPECT_TRUE(shortcuts.contains(QString(text).remove('&'))) << text;
    EXPECT_TRUE(shortcuts.contains(action->shortcut().toString(QKeySequence::NativeText))) << text;
  }
  EXPECT_TRUE(shortcuts.contains("Undo"));
  // A shortcut changed at run time shows the next time the page opens.
  menuAction(*window_, "&Top")->setShortcut(QKeySequence("Ctrl+Alt+T"));
  keys->trigger();
  EXPECT_TRUE(pageText(*window_, "shortcutsDialog").contains("Ctrl+Alt+T"));

  menuAction(*window_, "&How to read the views")->trigger();
  const QString guide = pageText(*window_, "viewGuideDialog");
  EXPECT_TRUE(guide.contains("super-vertices"));
  EXPECT_TRUE(guide.contains("limited by"));
  menuAction(*window_, "&About IA Studio")->trigger();
  const QString about = pageText(*window_, "aboutDialog");
  EXPECT_TRUE(about.contains("IA Studio 0."));
  EXPECT_TRUE(about.contains(qVersion()));
  // The pages are beside the window, not in front of it: the model stays usable.
  EXPECT_FALSE(window_->findChild<QDialog*>("aboutDialog")->isModal());
}

TEST_F(GuiTest, EveryFieldOfThePanelsSaysWhatItDoes) {
  // The curve panel, a surface's panel with its vertex rows, the Curves and Constraints docks.
  window_->select(PickedEntity{EntityKind::Surface, camTop()});
  QApplication::processEvents();
  int fields = 0;
  for (QWidget* panel :
       std::initializer_list<QWidget*>{window_->curvePanel(), window_->surfacePanel(),
                                       window_->curveTable(), window_->constraintsPanel()})
    for (QWidget* w : panel->findChildren<QWidget*>()) {
      const bool field = qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w) ||
                         qobject_cast<QLineEdit*>(w) || qobject_cast<QAbstractButton*>(w);
      // Parts of Qt's own widgets (a spin box's line edit, a table's corner button, a line
      // edit's clear button) are not fields.
      QWidget* parent = w->parentWidget();
      if (!field || qobject_cast<QAbstractSpinBox*>(parent) || qobject_cast<QComboBox*>(parent) ||
          qobject_cast<QAbstractScrollArea*>(parent) || qobject_cast<QLineEdit*>(parent))
        continue;
      ++fields;
      EXPECT_FALSE(w->toolTip().isEmpty())
          << w->metaObject()->className() << " '" << w->objectName().toStdString() << "' in "
          << panel->metaObject()->className();
    }
  EXPECT_GE(fields, 15);
}

TEST_F(GuiTest, EveryMenuCommandSaysWhatItDoes) {
  // Hovering a command shows a tooltip and the status bar says the same: every action of every
  // menu (not separators or submenus), the examples included.
  int commands = 0;
  for (QAction* top : window_->menuBar()->actions()) {
    QMenu* menu = top->menu();
    ASSERT_NE(menu, nullptr) << top->text().toStdString();
    EXPECT_TRUE(menu->toolTipsVisible()) << menu->title().toStdString();
    for (QAction* a : menu->actions()) {
      if (a->isSeparator() || a->menu()) continue;
      ++commands;
      EXPECT_FALSE(a->statusTip().isEmpty()) << a->text().toStdString();
      EXPECT_EQ(a->toolTip(), a->statusTip()) << a->text().toStdString();
    }
  }
  EXPECT_GE(commands, 35);
}
