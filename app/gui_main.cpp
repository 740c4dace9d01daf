// iastudio [MODEL]: the desktop application.

#include <QApplication>
#include <QSurfaceFormat>

#include "main_window.h"

int main(int argc, char** argv) {
  // Before QApplication: the GL format VTK needs (without DeprecatedFunctions wide lines
  // silently draw 1 px wide).
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setOption(QSurfaceFormat::DeprecatedFunctions);
  QSurfaceFormat::setDefaultFormat(format);

  QApplication app(argc, argv);
  QApplication::setApplicationName("IA Studio");
  iastudio::ui::MainWindow window;
  window.show();
  const QStringList args = QApplication::arguments();
  if (args.size() > 1) window.openModel(args.at(1));
  return QApplication::exec();
}
