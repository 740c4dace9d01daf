// iastudio [MODEL]: the desktop application.

#include <QApplication>
#include <QCommandLineParser>
#include <QRegularExpression>

#include "main_window.h"
#include "vtk_surface_format.h"

int main(int argc, char** argv) {
  iastudio::ui::useVtkSurfaceFormat();  // before QApplication

  QApplication app(argc, argv);
  QApplication::setApplicationName("IA Studio");
  QCommandLineParser parser;
  parser.setApplicationDescription("IA Studio: interval assignment for swept hex meshing");
  parser.addHelpOption();
  parser.addPositionalArgument("MODEL", "STEP/BREP file, example:NAME or a project (.iaproj)");
  const QCommandLineOption select("select", "Select an entity after opening: surface:N or curve:N",
                                  "entity");
  parser.addOption(select);
  parser.process(app);

  iastudio::ui::MainWindow window;
  window.show();
  const QString first = parser.positionalArguments().value(0);
  const bool opened = !first.isEmpty() && (first.endsWith(".iaproj") ? window.openProject(first)
                                                                     : window.openModel(first));
  if (opened && parser.isSet(select)) {
    const auto match = QRegularExpression("^(surface|curve):(\\d+)$").match(parser.value(select));
    if (match.hasMatch()) {
      const auto kind = match.captured(1) == "surface" ? iastudio::EntityKind::Surface
                                                       : iastudio::EntityKind::Curve;
      const int id = match.captured(2).toInt();
      const auto* model = window.model();
      const size_t count =
          kind == iastudio::EntityKind::Surface ? model->surfaces().size() : model->curves().size();
      if (id >= 1 && static_cast<size_t>(id) <= count)
        window.select(iastudio::ui::PickedEntity{kind, id});
    }
  }
  return QApplication::exec();
}
