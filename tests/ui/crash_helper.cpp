// Crash-recovery helper: opens the l-block, makes two edits, waits for the autosave, then dies
// by SIGKILL (no clean shutdown of any kind). gui_test runs it and checks what the next start
// offers. Environment: IASTUDIO_AUTOSAVE_DIR and IASTUDIO_AUTOSAVE_MS, as the GUI reads them.

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <csignal>
#include <iostream>

#include "main_window.h"
#include "model_session.h"
#include "vtk_surface_format.h"

int main(int argc, char** argv) {
  iastudio::ui::useVtkSurfaceFormat();  // before QApplication
  QApplication app(argc, argv);
  iastudio::ui::MainWindow window;
  window.show();
  if (!window.openModel("example:l-block")) return 2;
  iastudio::Settings s = window.session()->settings();
  s.curves[1].intervals = 9;
  window.applySettings("Edit curve 1", s);
  s.surfaces[8].loopMin = 14;
  window.applySettings("Loop minimum of surface 8", s);
  QElapsedTimer clock;
  clock.start();
  while (!QFile::exists(window.autosavePath()) && clock.elapsed() < 10000)
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  std::cout << window.autosavePath().toStdString() << std::endl;
  std::raise(SIGKILL);
  return 3;
}
