#include "help_pages.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QWidget>
#include <QtGlobal>

namespace iastudio::ui {

namespace {

QString plain(QString text) { return text.remove('&'); }

void addShortcuts(const QMenu& menu, const QString& path, QString& rows) {
  for (QAction* action : menu.actions()) {
    if (QMenu* sub = action->menu()) {
      addShortcuts(*sub, path + " > " + plain(sub->title()), rows);
      continue;
    }
    if (action->shortcut().isEmpty()) continue;
    rows += QString("<tr><td>%1</td><td>%2</td><td><b>%3</b></td></tr>")
                .arg(path.toHtmlEscaped(), plain(action->text()).toHtmlEscaped(),
                     action->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped());
  }
}

}  // namespace

QString shortcutsHtml(const QWidget& window) {
  QString rows;
  if (const QMenuBar* bar = window.findChild<QMenuBar*>())
    for (QAction* top : bar->actions())
      if (const QMenu* menu = top->menu()) addShortcuts(*menu, plain(menu->title()), rows);
  return QObject::tr(
             "<h3>Keyboard shortcuts</h3><table cellpadding=\"3\">"
             "<tr><th align=\"left\">menu</th><th align=\"left\">command</th>"
             "<th align=\"left\">keys</th></tr>%1</table>"
             "<p>In the view: left drag rotates, middle drag (or Shift+left) pans, the "
             "wheel zooms; a click selects the curve or surface under the pointer, a "
             "click on the background clears the selection.</p>")
      .arg(rows);
}

QString viewGuideHtml() {
  return QObject::tr(
      "<h3>How to read the views</h3>"
      "<p><b>Surfaces.</b> Without a sweep every volume has its own muted tint. With a sweep the "
      "linking surfaces of each linking set share a colour (named in the legend, top left); "
      "source surfaces are green, targets red. No two linking sets of a view share a colour, "
      "and none is near green, red or the selection's orange; the first nine are chosen to "
      "stay apart for colour-blind eyes too.</p>"
      "<p><b>Sweep markers.</b> Large spheres are super-vertices (a source or target surface "
      "collapsed to one node of the sweep graph, labelled <i>source N</i> / <i>target N</i>); "
      "small spheres tied to them are sub-vertices, one per loop, each sized to fit its loop (a "
      "small hole's marker stays inside the hole's rim); tubes are the edge paths the "
      "graph search found, one per linking set, in the set's colour. Two paths of one source and "
      "target pair must have the same number of intervals: that is the sweep's row.</p>"
      "<p><b>Curves.</b> Dark lines; a curve shared by two volumes of a merged assembly is "
      "purple; the selected curve is orange and thick; the curves of a selected constraint row "
      "are thick. After a solve, dots along each curve are its mesh nodes and the number beside "
      "it its intervals (at its middle, or a quarter from an end where the middle is hidden), "
      "in blue; in grey they are the last ones found, not an answer to "
      "the present settings (while a solve runs past 0.2 s, or when the settings have no "
      "solution). View &gt; Colour curves by f colours them from green (at the goal) "
      "through yellow (f = 1.5) to red (f = 2 and more).</p>"
      "<p><b>A selected surface</b> shows its vertex types as glyphs (E end, S side, C corner, "
      "R reversal) and the i and j direction of each curve use as arrows: a mapped face's rows "
      "say the sums of opposite sides are equal.</p>"
      "<p><b>f</b> is the ratio of assigned intervals to goal, x/g above the goal and g/x below "
      "it, so 1 is the goal and 2 means twice or half. The Quality panel bins the curves by f "
      "(red: more intervals than the goal, blue: as many or fewer); the curve panel's "
      "<i>limited by</i> lists the rows and bounds a better count of that curve alone would "
      "break.</p>"
      "<p><b>View &gt; Transparent surfaces</b> shows what is inside: a blind hole's target, "
      "paths through the solid. <b>Wireframe</b> leaves the surfaces out.</p>"
      "<p><b>Labels</b> never cover one another: names and letters come first (a name that "
      "has no room at its marker moves up, down or aside, nearest first), then as many counts "
      "as fit, the longer curves first; zoom in to see more counts. No label is drawn under the "
      "legend or the colour bar.</p>"
      "<p>Rest the pointer on a curve or surface to see its name; View &gt; Pick chooses "
      "whether clicks find curves, surfaces or both.</p>"
      "<p>While you drag a model of more than 2,000 curves the markers, node marks and labels "
      "are left out so that the view follows the mouse; they come back on release.</p>");
}

QString aboutHtml() {
  return QObject::tr(
             "<h3>IA Studio %1</h3>"
             "<p>Interval assignment for hex meshing by sweeping: how many mesh edges every curve "
             "of a solid gets, so that every mapped, submapped and paved face and every swept "
             "volume can be meshed, as close to the goals from the sizes as the constraints "
             "allow.</p>"
             "<p>It implements Shepherd, Benzley and Mitchell, <i>Interval Assignment for "
             "Volumes with Holes</i> (the sweep graph, its paths and their rows), with an exact "
             "integer solver of Mitchell's lexicographic objective.</p>"
             "<p>Built on Qt %2, VTK, OpenCASCADE, lp_solve and LEMON.</p>")
      .arg(QStringLiteral(IASTUDIO_VERSION), QString::fromLatin1(qVersion()));
}

}  // namespace iastudio::ui
