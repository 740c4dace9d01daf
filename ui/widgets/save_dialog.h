#pragma once
// Save dialogs that honour the chosen file type: a name typed without an extension gets the
// selected filter's ("cam" with "Cubit journal (*.jou)" becomes "cam.jou"), so an export is
// written in the format the user picked and a project is a file the Open dialog lists.

#include <QString>

class QWidget;

namespace iastudio::ui {

/// `path` with the first extension of `filter` ("Cubit journal (*.jou)") added when it has none.
[[nodiscard]] QString withFilterSuffix(const QString& path, const QString& filter);
/// QFileDialog::getSaveFileName, then withFilterSuffix with the filter the user selected.
[[nodiscard]] QString askSaveFileName(QWidget* parent, const QString& title,
                                      const QString& filters);

}  // namespace iastudio::ui
