#pragma once
// Runs a job off the GUI thread behind a window-modal progress dialog (shown after 0.3 s), so the
// window keeps repainting while a model loads or merges. Included only by the main window's
// sources.

#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrent>
#include <atomic>
#include <exception>
#include <memory>
#include <optional>
#include <utility>

namespace iastudio::ui {

/// The job's result, or nullopt when the user pressed Cancel (then `stop`, when given, is set
/// for the job to look at; a job that cannot stop runs on and its result is dropped). With no
/// `stop` the dialog has no Cancel button. An exception of the job is thrown here, on the GUI
/// thread.
template <typename Job>
auto runInBackground(QWidget* parent, const QString& label, Job job,
                     const std::shared_ptr<std::atomic<bool>>& stop = nullptr)
    -> std::optional<decltype(job())> {
  using Value = decltype(job());
  struct Outcome {
    std::optional<Value> value;
    std::exception_ptr error;
  };
  QProgressDialog progress(label, stop ? QProgressDialog::tr("Cancel") : QString(), 0, 0, parent);
  progress.setWindowModality(Qt::WindowModal);
  progress.setAutoReset(false);
  progress.setMinimumDuration(300);
  progress.setValue(0);  // starts the 0.3 s show timer (the constructor's runs 4 s)
  QFutureWatcher<Outcome> watcher;
  QEventLoop wait;
  QObject::connect(&watcher, &QFutureWatcher<Outcome>::finished, &wait, &QEventLoop::quit);
  if (stop) QObject::connect(&progress, &QProgressDialog::canceled, &wait, &QEventLoop::quit);
  watcher.setFuture(QtConcurrent::run([job = std::move(job)]() mutable {
    Outcome outcome;
    try {
      outcome.value.emplace(job());
    } catch (...) {
      outcome.error = std::current_exception();
    }
    return outcome;
  }));
  if (!watcher.isFinished()) wait.exec();
  if (!watcher.isFinished()) {  // cancelled
    if (stop) stop->store(true);
    return std::nullopt;
  }
  progress.reset();
  // Taken, not copied: a model's result is its whole topology and display triangles (copying
  // plate-holes-1000's was about 20 ms on the GUI thread).
  Outcome outcome = watcher.future().takeResult();
  if (outcome.error) std::rethrow_exception(outcome.error);
  return std::move(outcome.value);
}

}  // namespace iastudio::ui
