#pragma once
// Live re-solving: every change of the constraint system asks for a solve; the first after a
// quiet spell starts at once, later ones within 100 ms are debounced (typing), solved off the
// GUI thread (QtConcurrent), and only the newest request's
// result is delivered, so the GUI never blocks and never shows a stale answer. A request stops a
// solve still running for an older one (SolveOptions::interrupt), so a long solve never delays
// the answer to the newest edit. Components an edit did not touch keep their answers
// (SolveCache), so an edit re-solves only its own part.

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <atomic>
#include <memory>

#include "iastudio/model_solve.h"

namespace iastudio::ui {

class SolveRunner : public QObject {
  Q_OBJECT

 public:
  explicit SolveRunner(QObject* parent = nullptr);
  ~SolveRunner() override;
  /// Asks for a solve of this state; supersedes every earlier request. The runner shares the
  /// (immutable) model and system with the session instead of copying them.
  void request(std::shared_ptr<const Model> model, std::shared_ptr<const ConstraintSystem> system);
  [[nodiscard]] bool busy() const { return pending_ || watcher_.isRunning(); }
  /// Whether the last solution delivered answers the newest request (nothing newer is pending).
  [[nodiscard]] bool current() const { return !busy() && delivered_ == generation_; }
  /// The user's Cancel: stops the running solve, whose best point so far is still delivered
  /// (SolveResult::interrupted), and drops a request still waiting to start.
  void cancel();
  /// Seconds the running solve has taken so far; 0 when none runs.
  [[nodiscard]] double runningSeconds() const;
  /// Wall-clock limit of each solve (20 s unless set; "Solve longer" raises it).
  void setTimeLimit(double seconds) { timeLimit_ = seconds; }
  [[nodiscard]] double timeLimit() const { return timeLimit_; }

 signals:
  /// A solve started off the GUI thread.
  void started();
  /// The newest request's solution.
  void solved(const iastudio::ModelSolution& solution);

 private:
  void start();

  /// A solution with the request it answers.
  struct Answer {
    int generation = 0;
    ModelSolution solution;
  };

  QTimer debounce_;
  QFutureWatcher<Answer> watcher_;
  QElapsedTimer runningSince_;
  double timeLimit_ = 20;
  std::shared_ptr<const Model> model_;
  std::shared_ptr<const ConstraintSystem> system_;
  std::shared_ptr<SolveCache> cache_ = std::make_shared<SolveCache>();
  /// Set to stop the running solve once a newer request makes its answer useless.
  std::shared_ptr<std::atomic<bool>> stopRunning_;
  int generation_ = 0;  ///< of the newest request
  int delivered_ = -1;  ///< of the last solution delivered
  bool pending_ = false;
};

}  // namespace iastudio::ui
