#include "app/gui/reconstruct_panel.hpp"

#include <QAction>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStringList>
#include <QTimer>
#include <QVBoxLayout>

#include "app/gui/stage_status.hpp"
#include "core/pipeline/demo.hpp"
#include "core/pipeline/parameter_table.hpp"
#include "widgets/parameter_panel.hpp"
#include "widgets/parameter_texts.hpp"

namespace wl::gui {

bool isCheapStage(const std::string& stage) {
  return stage == kStageOccupancyExport || stage == kStageMesh;
}

ReconstructPanel::ReconstructPanel(QUndoStack* stack, QWidget* parent)
    : QWidget(parent),
      job_(new ReconstructJob(this)),
      params_(new widgets::ParameterPanel(stack)),
      reconstruct_action_(new QAction(tr("&Reconstruct"), this)),
      run_button_(new QPushButton(tr("Reconstruct"), this)),
      cancel_button_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      stages_(new StageStatus(params_, job_, this)),
      auto_update_(new QCheckBox(tr("Auto-update"), this)),
      auto_timer_(new QTimer(this)) {
  setObjectName(QStringLiteral("reconstructPanel"));
  job_->setObjectName(QStringLiteral("reconstructJob"));
  params_->setObjectName(QStringLiteral("parameterPanel"));
  reconstruct_action_->setObjectName(QStringLiteral("reconstructAction"));
  reconstruct_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reconstruct_action_->setToolTip(
      tr("Run the reconstruction with these parameters in the background "
         "(only the stages a changed parameter made stale run again)"));
  run_button_->setObjectName(QStringLiteral("reconstructButton"));
  run_button_->setToolTip(reconstruct_action_->toolTip());
  cancel_button_->setObjectName(QStringLiteral("cancelButton"));
  cancel_button_->setToolTip(tr("Stop the running reconstruction (within a second)"));
  progress_->setObjectName(QStringLiteral("reconstructProgress"));
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  progress_->setFormat(QStringLiteral("%p%"));
  status_->setObjectName(QStringLiteral("reconstructStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_->setText(tr("Open a mission, set the parameters and press Reconstruct."));
  stages_->setObjectName(QStringLiteral("stageStatus"));
  auto_update_->setObjectName(QStringLiteral("autoUpdate"));
  auto_update_->setToolTip(
      tr("After an edit that leaves only the occupancy export and the mesh stale, "
         "reconstruct by itself (seconds; never ICP or the fusion)"));
  auto_update_->setChecked(QSettings().value(QStringLiteral("reconstruct/autoUpdate")).toBool());
  auto_timer_->setObjectName(QStringLiteral("autoUpdateTimer"));
  auto_timer_->setSingleShot(true);
  auto_timer_->setInterval(500);  // a spin-box drag is one run, after it stops

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_button_, 1);
  buttons->addWidget(cancel_button_);
  buttons->addWidget(auto_update_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(params_, 1);  // it scrolls its own rows (the filter field stays on top)

  connect(reconstruct_action_, &QAction::triggered, this, [this] { startReconstruction(); });
  connect(run_button_, &QPushButton::clicked, reconstruct_action_, &QAction::trigger);
  connect(cancel_button_, &QPushButton::clicked, this, &ReconstructPanel::cancel);
  connect(job_, &ReconstructJob::progressChanged, this, &ReconstructPanel::onProgress);
  connect(job_, &ReconstructJob::runningChanged, this, [this](bool running) {
    syncEnabled();
    emit runningChanged(running);
    if (!running && auto_pending_) {
      auto_pending_ = false;
      maybeAutoUpdate();
    }
  });
  connect(stages_, &StageStatus::changed, this, [this](const QString& key) {
    if (!key.isEmpty()) maybeAutoUpdate();
  });
  connect(auto_update_, &QCheckBox::toggled, this, [this](bool on) {
    QSettings().setValue(QStringLiteral("reconstruct/autoUpdate"), on);
    if (!on) auto_timer_->stop();
  });
  connect(auto_timer_, &QTimer::timeout, this, [this] {
    if (job_->isRunning())
      auto_pending_ = true;
    else
      startReconstruction();
  });
  connect(job_, &ReconstructJob::finished, this,
          [this](std::shared_ptr<const ReconstructionResult> r) {
            progress_->setValue(progress_->maximum());
            status_->setText(summaryText(*r));
            emit statusMessage(tr("Reconstruction done: %1").arg(summaryText(*r)));
            emit resultReady(std::move(r));
          });
  connect(job_, &ReconstructJob::failed, this, [this](const QString& message) {
    progress_->setValue(0);
    status_->setText(tr("Failed: %1").arg(message));
    emit statusMessage(tr("Reconstruction failed: %1").arg(message));
  });
  connect(job_, &ReconstructJob::cancelled, this, [this] {
    progress_->setValue(0);
    status_->setText(tr("Cancelled."));
    emit statusMessage(tr("Reconstruction cancelled"));
  });
  syncEnabled();
}

ReconstructPanel::~ReconstructPanel() = default;

void ReconstructPanel::setInput(const std::filesystem::path& input, bool demo) {
  input_ = input;
  demo_ = demo;
  out_dir_.clear();
  mode_ = ReconstructMode::Offline;
  syncEnabled();
  syncTarget();
}

void ReconstructPanel::setOutputDir(const std::filesystem::path& dir) {
  out_dir_ = dir;
  syncTarget();
}

void ReconstructPanel::setMode(ReconstructMode mode) {
  mode_ = mode;
  syncTarget();
}

void ReconstructPanel::syncTarget() { stages_->setTarget(input_, outputDir(), mode_); }

void ReconstructPanel::maybeAutoUpdate() {
  if (!auto_update_->isChecked() || !stages_->outOfDate()) return;
  QStringList expensive;
  for (const std::string& stage : stages_->staleStages())
    if (!isCheapStage(stage)) expensive << widgets::parameterText(stageLabel(stage));
  if (!expensive.isEmpty()) {
    auto_timer_->stop();
    status_->setText(tr("Auto-update waits: %1 must run again; press Reconstruct.")
                         .arg(expensive.join(QStringLiteral(", "))));
    return;
  }
  auto_timer_->start();
}

std::filesystem::path ReconstructPanel::outputDir() const {
  if (!out_dir_.empty()) return out_dir_;
  if (demo_) return demo::resultDir();
  return input_.empty() ? std::filesystem::path() : ReconstructJob::defaultOutputDir(input_);
}

bool ReconstructPanel::startReconstruction() {
  if (job_->isRunning() || (input_.empty() && !demo_)) return false;
  ReconstructRequest r;
  r.input = input_;
  r.out_dir = out_dir_;
  r.demo = demo_;
  r.params = params_->parameters();
  r.mode = mode_;
  progress_->setValue(0);
  status_->setText(tr("Starting..."));
  return job_->start(std::move(r));
}

void ReconstructPanel::cancel() {
  if (!job_->isRunning()) return;
  job_->cancel();
  status_->setText(tr("Cancelling..."));
}

void ReconstructPanel::syncEnabled() {
  const bool running = job_->isRunning();
  const bool can_run = !running && (!input_.empty() || demo_);
  reconstruct_action_->setEnabled(can_run);
  run_button_->setEnabled(can_run);
  cancel_button_->setEnabled(running);
}

void ReconstructPanel::onProgress(double fraction, const QString& stage, const QString& message) {
  if (!job_->isRunning()) return;  // a late update after the end
  progress_->setValue(static_cast<int>(fraction * progress_->maximum()));
  const QString text = message.isEmpty() ? stage : tr("%1: %2").arg(stage, message);
  status_->setText(text);
  emit statusMessage(tr("Reconstructing: %1").arg(text));
}

}  // namespace wl::gui
