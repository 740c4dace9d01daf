#include "solve_runner.h"

#include <QtConcurrent/QtConcurrent>

namespace iastudio::ui {

SolveRunner::SolveRunner(QObject* parent) : QObject(parent) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(100);
  connect(&debounce_, &QTimer::timeout, this, &SolveRunner::start);
  connect(&watcher_, &QFutureWatcher<Answer>::finished, this, [this] {
    const Answer answer = watcher_.result();
    if (answer.generation == generation_) {
      delivered_ = answer.generation;
      emit solved(answer.solution);
    }
    if (pending_ && !debounce_.isActive()) start();  // a request came in while solving
  });
}

SolveRunner::~SolveRunner() {
  if (stopRunning_) *stopRunning_ = true;
  watcher_.waitForFinished();
}

void SolveRunner::request(std::shared_ptr<const Model> model,
                          std::shared_ptr<const ConstraintSystem> system) {
  model_ = std::move(model);
  system_ = std::move(system);
  ++generation_;
  pending_ = true;
  if (stopRunning_) *stopRunning_ = true;
  // The first request after a quiet spell (a committed edit: Return, a combo box, a checkbox)
  // solves at once; requests inside the next 100 ms (typing) wait for the quiet to return and
  // solve once for the newest.
  const bool quiet = !debounce_.isActive() && !watcher_.isRunning();
  debounce_.start();
  if (quiet) start();
}

void SolveRunner::start() {
  if (!pending_) return;
  if (watcher_.isRunning()) return;  // picked up when the running solve finishes
  pending_ = false;
  const auto model = model_;
  const auto system = system_;
  const int generation = generation_;
  const auto cache = cache_;
  stopRunning_ = std::make_shared<std::atomic<bool>>(false);
  const auto stop = stopRunning_;
  const double limit = timeLimit_;
  runningSince_.start();
  watcher_.setFuture(QtConcurrent::run([model, system, generation, cache, stop, limit] {
    return Answer{generation, solveModel(*model, *system, limit, cache.get(), stop.get())};
  }));
  emit started();
}

void SolveRunner::cancel() {
  debounce_.stop();
  pending_ = false;
  if (stopRunning_) *stopRunning_ = true;
}

double SolveRunner::runningSeconds() const {
  return watcher_.isRunning() ? static_cast<double>(runningSince_.elapsed()) / 1000 : 0.0;
}

}  // namespace iastudio::ui
