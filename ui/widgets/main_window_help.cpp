// The main window's Help menu: shortcuts, how to read the views, About. Each page opens in its
// own non-modal window, so it can stay open beside the model.

#include <QDialog>
#include <QMenuBar>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "help_pages.h"
#include "main_window.h"

namespace iastudio::ui {

void MainWindow::addHelpMenu() {
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  auto page = [this](const QString& title, const char* name, std::function<QString()> html) {
    return [this, title, name, html] {
      auto* dialog = findChild<QDialog*>(name);
      if (!dialog) {
        dialog = new QDialog(this);
        dialog->setObjectName(name);
        dialog->setWindowTitle(title);
        dialog->resize(560, 480);
        auto* text = new QTextBrowser(dialog);
        text->setOpenExternalLinks(false);
        (new QVBoxLayout(dialog))->addWidget(text);
      }
      dialog->findChild<QTextBrowser*>()->setHtml(html());  // shortcuts can change
      dialog->show();
      dialog->raise();
    };
  };
  QAction* keys = describe(help->addAction(tr("&Keyboard shortcuts"), this,
                                           page(tr("Keyboard shortcuts"), "shortcutsDialog",
                                                [this] { return shortcutsHtml(*this); })),
                           tr("Every shortcut of the menus, as they are now"));
  keys->setShortcut(QKeySequence::HelpContents);
  describe(help->addAction(tr("&How to read the views"), this,
                           page(tr("How to read the views"), "viewGuideDialog", viewGuideHtml)),
           tr("What the colours, markers, arrows and labels of the views mean"));
  help->addSeparator();
  describe(help->addAction(tr("&About IA Studio"), this,
                           page(tr("About IA Studio"), "aboutDialog", aboutHtml)),
           tr("The version, the paper it implements and the libraries it uses"));
}

}  // namespace iastudio::ui
