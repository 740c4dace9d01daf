#include "solve_indicator.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <algorithm>

#include "iastudio/model_solve.h"
#include "solve_runner.h"

namespace iastudio::ui {

SolveIndicator::SolveIndicator(SolveRunner* runner, QWidget* parent)
    : QWidget(parent),
      runner_(runner),
      label_(new QLabel(this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      continue_(new QPushButton(this)),
      timer_(new QTimer(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(cancel_);
  layout->addWidget(continue_);
  cancel_->setToolTip(tr("Stop the solve; its best point so far is shown"));
  cancel_->hide();
  continue_->hide();
  // As tall as with a button showing, always: a status bar that grew when Cancel appeared
  // shrank the view, and the resized view drew everything anew (113 ms on plate-holes-1000).
  setMinimumHeight(std::max(cancel_->sizeHint().height(), continue_->sizeHint().height()));
  timer_->setInterval(100);
  connect(timer_, &QTimer::timeout, this, &SolveIndicator::tick);
  connect(runner_, &SolveRunner::started, this, [this] {
    continue_->hide();
    label_->clear();
    timer_->start();
  });
  connect(runner_, &SolveRunner::solved, this, &SolveIndicator::showOutcome);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    runner_->cancel();
    cancel_->hide();
    label_->setText(tr("stopping..."));
  });
  connect(continue_, &QPushButton::clicked, this, [this] {
    continue_->hide();
    emit continueRequested(nextLimit_);
  });
}

QString SolveIndicator::text() const { return label_->text(); }

void SolveIndicator::tick() {
  if (!runner_->busy()) {
    timer_->stop();
    cancel_->hide();
    if (label_->text().startsWith(tr("solving")) || label_->text() == tr("stopping..."))
      label_->clear();  // superseded or cancelled before it started: nothing was delivered
    return;
  }
  const double seconds = runner_->runningSeconds();
  if (seconds < 0.2) return;
  if (label_->text() == tr("stopping...")) return;
  label_->setText(tr("solving... %1 s (intervals shown are from before)")
                      .arg(QString::number(seconds, 'f', 1)));
  cancel_->show();
}

void SolveIndicator::showOutcome(const ModelSolution& solution) {
  timer_->stop();
  cancel_->hide();
  const SolveResult& r = solution.result;
  const bool partial = r.status == iastudio::SolveStatus::Feasible ||
                       r.status == iastudio::SolveStatus::NoSolutionInTime;
  if (!partial) {
    label_->clear();
    continue_->hide();
    return;
  }
  const QString what = r.status == iastudio::SolveStatus::Feasible
                           ? tr("best point so far, not proved optimal")
                           : tr("no point found yet");
  // Only a solve that used its time is offered more: one that stopped early (its searches ended
  // without a proof) would give the same answer.
  const bool timeLimited = r.seconds >= 0.9 * runner_->timeLimit();
  if (r.interrupted) {
    nextLimit_ = runner_->timeLimit();
    label_->setText(tr("stopped by Cancel after %1 s: %2").arg(r.seconds, 0, 'f', 1).arg(what));
    continue_->setText(tr("Solve again"));
  } else if (timeLimited) {
    nextLimit_ = 4 * runner_->timeLimit();
    label_->setText(
        tr("the %1 s time limit ended the solve: %2").arg(runner_->timeLimit()).arg(what));
    continue_->setText(tr("Solve for %1 s").arg(nextLimit_));
  } else {
    label_->setText(tr("solved in %1 s: %2").arg(r.seconds, 0, 'f', 1).arg(what));
    continue_->hide();
    return;
  }
  continue_->show();
}

}  // namespace iastudio::ui
