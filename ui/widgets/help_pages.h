#pragma once
// The Help menu's pages, as HTML: every shortcut of the window's menus (read from the actions
// themselves, so the list is never out of date), how to read the views, and About.

#include <QString>

class QWidget;

namespace iastudio::ui {

/// A table of every action under `window`'s menu bar that has a shortcut: menu, action, keys.
[[nodiscard]] QString shortcutsHtml(const QWidget& window);
/// What each colour, marker and label of the 3-D view and the panels means.
[[nodiscard]] QString viewGuideHtml();
/// Name, version, what it implements, the libraries it runs on.
[[nodiscard]] QString aboutHtml();

}  // namespace iastudio::ui
