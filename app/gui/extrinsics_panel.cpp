#include "app/gui/extrinsics_panel.hpp"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>
#include <nlohmann/json.hpp>
#include <system_error>

#include "app/gui/project_document.hpp"
#include "app/gui/reconstruction_layers.hpp"
#include "app/gui/reconstruction_result.hpp"
#include "app/gui/refine_job.hpp"
#include "core/pipeline/pipeline.hpp"
#include "core/project/project_file.hpp"
#include "widgets/cloud_layer.hpp"
#include "widgets/parameter_panel.hpp"

namespace wl::gui {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// One slider row: what a tick is worth, how many ticks each side of the middle, and the
// spin box's range (the parameter table's) and decimals.
struct ValueSpec {
  const char* name;  // object names: extrinsicSlider_<name>, extrinsicSpin_<name>
  double tick;
  int half_ticks;
  double min, max;
  int decimals;
};
constexpr std::array<ValueSpec, ExtrinsicsPanel::kValues> kSpecs{{
    {"x", 0.001, 1000, -100, 100, 3},
    {"y", 0.001, 1000, -100, 100, 3},
    {"z", 0.001, 1000, -100, 100, 3},
    {"roll", 0.01, 1000, -360, 360, 2},
    {"pitch", 0.01, 1000, -360, 360, 2},
    {"yaw", 0.01, 1000, -360, 360, 2},
    {"clock", 0.001, 500, -5, 5, 3},
}};

constexpr int kTuningCommandId = 0x6000;

bool sameExtrinsics(const sonar::Extrinsics& a, const sonar::Extrinsics& b) {
  return a.translation_m == b.translation_m && a.rpy_deg == b.rpy_deg &&
         a.clock_offset_s == b.clock_offset_s;
}

bool sameState(const TuningState& a, const TuningState& b) {
  return sameExtrinsics(a.sets[0], b.sets[0]) && sameExtrinsics(a.sets[1], b.sets[1]) &&
         a.has_b == b.has_b && a.shown == b.shown;
}

// One tuning edit: the whole state before and after. Edits of the same value within one
// drag (the same drag number) merge into one step.
class TuningCommand : public QUndoCommand {
 public:
  TuningCommand(const QString& text, ExtrinsicsPanel* panel, TuningState before, TuningState after,
                int value, int drag)
      : QUndoCommand(text),
        panel_(panel),
        before_(std::move(before)),
        after_(std::move(after)),
        value_(value),
        drag_(drag) {}
  void redo() override { panel_->applyState(after_); }
  void undo() override { panel_->applyState(before_); }
  int id() const override { return kTuningCommandId; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = static_cast<const TuningCommand*>(other);
    if (o->panel_ != panel_ || o->value_ != value_ || o->drag_ != drag_ || value_ < 0) return false;
    after_ = o->after_;
    if (sameState(after_, before_)) setObsolete(true);  // dragged back to where it started
    return true;
  }

 private:
  ExtrinsicsPanel* panel_;
  TuningState before_, after_;
  int value_;  // the value edited; -1: A/B, never merged
  int drag_;
};

// The history record of an Apply: appended when it differs from the last (as
// wl::recordExtrinsics does), removed again on undo.
class RecordExtrinsicsCommand : public QUndoCommand {
 public:
  RecordExtrinsicsCommand(ProjectDocument* doc, ExtrinsicRecord record, QUndoCommand* parent)
      : QUndoCommand(parent), doc_(doc), record_(std::move(record)) {}
  void redo() override {
    auto& h = doc_->project().extrinsics_history;
    added_ = h.empty() || h.back().translation_m != record_.translation_m ||
             h.back().rpy_deg != record_.rpy_deg;
    if (added_) h.push_back(record_);
  }
  void undo() override {
    auto& h = doc_->project().extrinsics_history;
    if (added_ && !h.empty()) h.pop_back();
  }

 private:
  ProjectDocument* doc_;
  ExtrinsicRecord record_;
  bool added_ = false;
};

}  // namespace

ExtrinsicsPanel::ExtrinsicsPanel(QUndoStack* stack, widgets::ParameterPanel* parameters,
                                 ProjectDocument* doc, ReconstructionLayers* layers,
                                 QWidget* parent)
    : QWidget(parent),
      stack_(stack),
      parameters_(parameters),
      doc_(doc),
      layers_(layers),
      refine_job_(new RefineJob(this)),
      timer_(new QTimer(this)) {
  setObjectName(QStringLiteral("extrinsicsPanel"));
  timer_->setSingleShot(true);
  timer_->setInterval(0);  // the next pass of the event loop: every event before it coalesced
  connect(timer_, &QTimer::timeout, this, &ExtrinsicsPanel::reproject);
  build();
  setResult(nullptr);
}

ExtrinsicsPanel::~ExtrinsicsPanel() = default;

void ExtrinsicsPanel::build() {
  auto* layout = new QVBoxLayout(this);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("extrinsicsStatus"));
  status_->setWordWrap(true);
  layout->addWidget(status_);

  controls_ = new QWidget(this);
  auto* grid = new QGridLayout(controls_);
  grid->setContentsMargins(0, 0, 0, 0);
  const std::array<QString, kValues> labels{tr("x"),     tr("y"),   tr("z"),           tr("Roll"),
                                            tr("Pitch"), tr("Yaw"), tr("Clock offset")};
  const std::array<QString, kValues> units{tr(" m"), tr(" m"), tr(" m"), tr(" °"),
                                           tr(" °"), tr(" °"), tr(" s")};
  const std::array<QString, kValues> tips{
      tr("Sonar position in the LiDAR frame: x (m)"),
      tr("Sonar position in the LiDAR frame: y (m)"),
      tr("Sonar position in the LiDAR frame: z (m)"),
      tr("Sonar roll relative to the LiDAR frame (degrees)"),
      tr("Sonar pitch relative to the LiDAR frame (degrees)"),
      tr("Sonar yaw relative to the LiDAR frame (degrees)"),
      tr("Added to every ping time before its pose is looked up (s)")};
  for (int i = 0; i < kValues; ++i) {
    const ValueSpec& s = kSpecs[static_cast<std::size_t>(i)];
    auto* label = new QLabel(labels[static_cast<std::size_t>(i)], controls_);
    auto* slider = new QSlider(Qt::Horizontal, controls_);
    slider->setObjectName(QStringLiteral("extrinsicSlider_%1").arg(QLatin1String(s.name)));
    slider->setRange(-s.half_ticks, s.half_ticks);
    slider->setPageStep(s.half_ticks / 10);
    slider->setToolTip(
        tips[static_cast<std::size_t>(i)] + QLatin1Char('\n') +
        tr("The slider spans %1 either side of the value it started from")
            .arg(QString::number(s.tick * s.half_ticks) + units[static_cast<std::size_t>(i)]));
    auto* spin = new QDoubleSpinBox(controls_);
    spin->setObjectName(QStringLiteral("extrinsicSpin_%1").arg(QLatin1String(s.name)));
    spin->setRange(s.min, s.max);
    spin->setDecimals(s.decimals);
    spin->setSingleStep(s.tick);
    spin->setSuffix(units[static_cast<std::size_t>(i)]);
    spin->setKeyboardTracking(false);  // typed text applies on Enter, not per key
    spin->setToolTip(tips[static_cast<std::size_t>(i)]);
    grid->addWidget(label, i, 0);
    grid->addWidget(slider, i, 1);
    grid->addWidget(spin, i, 2);
    sliders_[static_cast<std::size_t>(i)] = slider;
    spins_[static_cast<std::size_t>(i)] = spin;
    // A drag (press to release) is one undo step; so is a spin-box edit until it loses
    // the focus or Enter is pressed.
    connect(slider, &QSlider::sliderPressed, this, [this] { ++drag_; });
    connect(slider, &QSlider::valueChanged, this, [this, i, slider](int ticks) {
      const ValueSpec& v = kSpecs[static_cast<std::size_t>(i)];
      setValue(i, centre_[static_cast<std::size_t>(i)] + ticks * v.tick, slider->isSliderDown());
    });
    connect(spin, &QDoubleSpinBox::valueChanged, this,
            [this, i](double value) { setValue(i, value, true); });
    connect(spin, &QDoubleSpinBox::editingFinished, this, [this] { ++drag_; });
  }
  grid->setColumnStretch(1, 1);
  layout->addWidget(controls_);

  score_ = new QLabel(this);
  score_->setObjectName(QStringLiteral("extrinsicsScore"));
  score_->setWordWrap(true);
  score_->setToolTip(
      tr("How far the sonar's detections lie from the LiDAR's vertical faces continued below "
         "the water (docs/sonar.md \"Consistency score\"): the RMS of the residuals, each capped, "
         "over the detections that have a face near. Lower is better."));
  layout->addWidget(score_);
  ab_ = new QLabel(this);
  ab_->setObjectName(QStringLiteral("extrinsicsAB"));
  ab_->setTextFormat(Qt::RichText);
  layout->addWidget(ab_);

  auto* buttons = new QHBoxLayout;
  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setObjectName(QStringLiteral("applyExtrinsics"));
  apply_->setToolTip(
      tr("Write the values shown into the reconstruction parameters and the project's "
         "extrinsics history; Reconstruct then rebuilds the sonar part with them"));
  store_b_ = new QPushButton(tr("Store as B"), this);
  store_b_->setObjectName(QStringLiteral("storeExtrinsicsB"));
  store_b_->setToolTip(tr("Keep the values shown as set B, to compare with set A"));
  toggle_ = new QPushButton(tr("Show B"), this);
  toggle_->setObjectName(QStringLiteral("toggleExtrinsicsAB"));
  buttons->addWidget(apply_);
  buttons->addWidget(store_b_);
  buttons->addWidget(toggle_);
  layout->addLayout(buttons);

  auto* refine_row = new QHBoxLayout;
  refine_ = new QPushButton(tr("Refine automatically"), this);
  refine_->setObjectName(QStringLiteral("refineExtrinsics"));
  refine_->setToolTip(
      tr("Fit the extrinsics and the clock offset to the LiDAR model in the "
         "background, starting from the values shown (waterline-cli calibrate)"));
  cancel_refine_ = new QPushButton(tr("Cancel"), this);
  cancel_refine_->setObjectName(QStringLiteral("cancelRefine"));
  cancel_refine_->setToolTip(tr("Stop the running refinement"));
  apply_refined_ = new QPushButton(tr("Apply refined"), this);
  apply_refined_->setObjectName(QStringLiteral("applyRefined"));
  apply_refined_->setToolTip(
      tr("Show the refined values and apply them, recorded as refined in "
         "the project's extrinsics history"));
  refine_row->addWidget(refine_);
  refine_row->addWidget(cancel_refine_);
  refine_row->addWidget(apply_refined_);
  layout->addLayout(refine_row);
  refine_progress_ = new QProgressBar(this);
  refine_progress_->setObjectName(QStringLiteral("refineProgress"));
  refine_progress_->setRange(0, 1000);
  refine_progress_->setVisible(false);
  layout->addWidget(refine_progress_);
  refine_result_ = new QLabel(this);
  refine_result_->setObjectName(QStringLiteral("refineResult"));
  refine_result_->setWordWrap(true);
  refine_result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(refine_result_);
  layout->addStretch(1);
  connect(refine_, &QPushButton::clicked, this, &ExtrinsicsPanel::refine);
  connect(cancel_refine_, &QPushButton::clicked, refine_job_, &RefineJob::cancel);
  connect(apply_refined_, &QPushButton::clicked, this, &ExtrinsicsPanel::applyRefined);
  connect(refine_job_, &RefineJob::progressChanged, this, [this](double f, const QString& message) {
    refine_progress_->setValue(static_cast<int>(std::lround(f * 1000)));
    refine_progress_->setFormat(message.isEmpty() ? QStringLiteral("%p%")
                                                  : message + QStringLiteral(" %p%"));
  });
  connect(refine_job_, &RefineJob::runningChanged, this, [this](bool running) {
    refine_progress_->setVisible(running);
    if (running) refine_progress_->setValue(0);
    setEnabledTuning(tuning_ != nullptr);
  });
  connect(refine_job_, &RefineJob::finished, this, &ExtrinsicsPanel::showRefined);
  connect(refine_job_, &RefineJob::failed, this, [this](const QString& m) {
    refine_result_->setText(tr("Refinement failed: %1").arg(m));
  });
  connect(refine_job_, &RefineJob::cancelled, this,
          [this] { refine_result_->setText(tr("Refinement cancelled.")); });
  connect(apply_, &QPushButton::clicked, this, &ExtrinsicsPanel::apply);
  connect(store_b_, &QPushButton::clicked, this, &ExtrinsicsPanel::storeAsB);
  connect(toggle_, &QPushButton::clicked, this, &ExtrinsicsPanel::toggleAB);
}

QString ExtrinsicsPanel::reason() const { return tuning_ ? QString() : reason_; }

void ExtrinsicsPanel::setEnabledTuning(bool on) {
  controls_->setEnabled(on);
  apply_->setEnabled(on);
  store_b_->setEnabled(on);
  toggle_->setEnabled(on && state_.has_b);
  const bool running = refine_job_->isRunning();
  refine_->setEnabled(on && !running);
  cancel_refine_->setEnabled(running);
  apply_refined_->setEnabled(on && !running && refined_.has_value());
  toggle_->setToolTip(on && !state_.has_b ? tr("Store a set as B first")
                                          : tr("Switch between set A and set B"));
}

void ExtrinsicsPanel::setResult(const std::shared_ptr<const ReconstructionResult>& r) {
  if (refine_job_->isRunning()) {  // its fit belongs to the old result
    refine_job_->cancel();
    refine_job_->wait(-1);
  }
  refined_.reset();
  refine_result_->clear();
  tuning_.reset();
  scores_ = {};
  scored_ = {};
  layers_->sonarTuningLayer()->setCloud(PointCloud{});
  if (!r) {
    reason_ =
        tr("Open or reconstruct a result in combined mode (LiDAR and sonar) to tune the "
           "sonar extrinsics against it.");
  } else if (!r->report.contains("stages") || !r->report["stages"].contains(kStageSonar)) {
    reason_ =
        tr("This result has no sonar stage: reconstruct the mission in combined mode to "
           "tune the sonar extrinsics.");
  } else {
    try {
      tuning_ = std::make_unique<ExtrinsicsTuning>(r->out_dir);
    } catch (const std::exception& e) {
      reason_ = tr("Cannot tune the sonar extrinsics of this result: %1")
                    .arg(QString::fromStdString(e.what()));
    }
  }
  if (!tuning_) {
    status_->setText(reason_);
    score_->clear();
    ab_->clear();
    setEnabledTuning(false);
    return;
  }
  const sonar::Extrinsics start = currentParameters();
  state_ = TuningState{{start, start}, false, 0};
  for (int i = 0; i < kValues; ++i) centre_[static_cast<std::size_t>(i)] = valueOf(start, i);
  status_->setText(tr("%L1 sonar detections re-projected against %L2 LiDAR faces. Drag a "
                      "slider: the \"Sonar (tuning)\" layer and the score follow.")
                       .arg(tuning_->detections())
                       .arg(tuning_->lidarFaces()));
  setEnabledTuning(true);
  syncWidgets();
  reproject();
  layers_->sonarTuningLayer()->setVisible(true);
}

sonar::Extrinsics ExtrinsicsPanel::currentParameters() const {
  // The parameters' values; extrinsics never set there are the mission's
  // (effectiveParameters), when the open input is the result's mission.
  ParameterSet p = parameters_->parameters();
  std::error_code ec;
  if (doc_->hasInput() && fs::equivalent(doc_->inputPath(), tuning_->inputs().mission, ec)) {
    p = effectiveParameters(p, doc_->sequence());
  } else {
    return tuning_->inputs().run_extrinsics;
  }
  sonar::Extrinsics e;
  e.translation_m = p.getVec3("sonar_to_lidar_translation_m");
  e.rpy_deg = p.getVec3("sonar_to_lidar_rpy_deg");
  e.clock_offset_s = p.getDouble("sonar_clock_offset_s");
  return e;
}

double ExtrinsicsPanel::valueOf(const sonar::Extrinsics& e, int i) const {
  if (i < 3) return e.translation_m(i);
  if (i < 6) return e.rpy_deg(i - 3);
  return e.clock_offset_s;
}

void ExtrinsicsPanel::setValueOf(sonar::Extrinsics& e, int i, double v) const {
  if (i < 3)
    e.translation_m(i) = v;
  else if (i < 6)
    e.rpy_deg(i - 3) = v;
  else
    e.clock_offset_s = v;
}

void ExtrinsicsPanel::setValue(int i, double v, bool merge) {
  if (!tuning_ || i < 0 || i >= kValues) return;
  const ValueSpec& s = kSpecs[static_cast<std::size_t>(i)];
  v = std::clamp(v, s.min, s.max);
  if (valueOf(extrinsics(), i) == v) return;
  if (!merge) ++drag_;
  TuningState after = state_;
  setValueOf(after.sets[after.shown], i, v);
  const std::array<QString, kValues> names{tr("x"),     tr("y"),   tr("z"),           tr("roll"),
                                           tr("pitch"), tr("yaw"), tr("clock offset")};
  stack_->push(new TuningCommand(tr("Tune sonar %1").arg(names[static_cast<std::size_t>(i)]), this,
                                 state_, after, i, drag_));
}

void ExtrinsicsPanel::applyState(const TuningState& s) {
  state_ = s;
  syncWidgets();
  scheduleUpdate();
}

void ExtrinsicsPanel::recentre(int i) {
  const ValueSpec& s = kSpecs[static_cast<std::size_t>(i)];
  const double v = valueOf(extrinsics(), i);
  if (std::abs(v - centre_[static_cast<std::size_t>(i)]) > s.tick * s.half_ticks)
    centre_[static_cast<std::size_t>(i)] = v;  // beyond the slider: it moves its middle there
}

void ExtrinsicsPanel::syncWidgets() {
  for (int i = 0; i < kValues; ++i) {
    const auto k = static_cast<std::size_t>(i);
    recentre(i);
    const double v = valueOf(extrinsics(), i);
    const QSignalBlocker b1(sliders_[k]), b2(spins_[k]);
    sliders_[k]->setValue(static_cast<int>(std::lround((v - centre_[k]) / kSpecs[k].tick)));
    spins_[k]->setValue(v);
  }
  toggle_->setText(state_.shown == 0 ? tr("Show B") : tr("Show A"));
  setEnabledTuning(tuning_ != nullptr);
}

void ExtrinsicsPanel::scheduleUpdate() {
  if (!timer_->isActive()) timer_->start();
}

void ExtrinsicsPanel::flush() {
  if (timer_->isActive()) {
    timer_->stop();
    reproject();
  }
}

void ExtrinsicsPanel::reproject() {
  if (!tuning_) return;
  const int shown = state_.shown;
  const sonar::Extrinsics& e = state_.sets[static_cast<std::size_t>(shown)];
  scores_[static_cast<std::size_t>(shown)] = tuning_->evaluate(e, &points_);
  scored_[static_cast<std::size_t>(shown)] = e;
  layers_->sonarTuningLayer()->setPoints(points_);
  const auto other = static_cast<std::size_t>(1 - shown);
  if (state_.has_b && (!scored_[other] || !sameExtrinsics(*scored_[other], state_.sets[other]))) {
    scores_[other] = tuning_->evaluate(state_.sets[other], &scratch_);
    scored_[other] = state_.sets[other];
  }
  showScores();
  emit reprojected();
}

void ExtrinsicsPanel::showScores() {
  const std::optional<TuningScore>& s = scores_[static_cast<std::size_t>(state_.shown)];
  if (!s) return;
  const double pct = s->points ? 100.0 * static_cast<double>(s->matched) / s->points : 0.0;
  score_->setText(tr("Score: %1 m (RMS of the capped residuals)\n"
                     "Median residual: %2 m\n"
                     "%L3 of %L4 detections near a LiDAR face (%5 %), %6 % of those within %7 m")
                      .arg(s->rms_m, 0, 'f', 4)
                      .arg(s->median_m, 0, 'f', 4)
                      .arg(s->matched)
                      .arg(s->points)
                      .arg(pct, 0, 'f', 1)
                      .arg(100.0 * s->inlier_fraction, 0, 'f', 1)
                      .arg(tuning_->capM(), 0, 'f', 2));
  auto part = [this](int set, const QString& name) {
    QString text;
    const auto k = static_cast<std::size_t>(set);
    if (set == 1 && !state_.has_b)
      text = tr("%1: not stored").arg(name);
    else if (scores_[k])
      text = tr("%1: %2 m").arg(name).arg(scores_[k]->rms_m, 0, 'f', 4);
    else
      text = name;
    return set == state_.shown ? QStringLiteral("<b>%1</b>").arg(text.toHtmlEscaped())
                               : text.toHtmlEscaped();
  };
  ab_->setText(part(0, tr("A")) + QStringLiteral(" &nbsp; ") + part(1, tr("B")));
}

void ExtrinsicsPanel::storeAsB() {
  if (!tuning_) return;
  TuningState after = state_;
  after.sets[1] = extrinsics();
  after.has_b = true;
  if (state_.shown == 1) after.sets[0] = state_.sets[0];
  stack_->push(new TuningCommand(tr("Store sonar extrinsics as B"), this, state_, after, -1, 0));
}

void ExtrinsicsPanel::toggleAB() {
  if (!tuning_ || !state_.has_b) return;
  TuningState after = state_;
  after.shown = 1 - state_.shown;
  stack_->push(new TuningCommand(
      after.shown == 1 ? tr("Show sonar extrinsics B") : tr("Show sonar extrinsics A"), this,
      state_, after, -1, 0));
}

void ExtrinsicsPanel::apply() {
  if (tuning_) applyValues(extrinsics(), "hand", tr("Apply sonar extrinsics"));
}

void ExtrinsicsPanel::applyRefined() {
  if (tuning_ && refined_)
    applyValues(refined_->value, "refined", tr("Apply refined sonar extrinsics"));
}

void ExtrinsicsPanel::applyValues(const sonar::Extrinsics& e, const std::string& how,
                                  const QString& text) {
  const Eigen::Vector3d& t = e.translation_m;
  const Eigen::Vector3d& r = e.rpy_deg;
  stack_->beginMacro(text);
  if (!sameExtrinsics(e, extrinsics())) {
    TuningState after = state_;
    after.sets[after.shown] = e;
    stack_->push(new TuningCommand(text, this, state_, after, -1, 0));
  }
  parameters_->edit("sonar_to_lidar_translation_m", json::array({t.x(), t.y(), t.z()}));
  parameters_->edit("sonar_to_lidar_rpy_deg", json::array({r.x(), r.y(), r.z()}));
  parameters_->edit("sonar_clock_offset_s", e.clock_offset_s);
  ExtrinsicRecord record;
  record.translation_m = t;
  record.rpy_deg = r;
  record.time = utcNowIso8601();
  record.how = how;
  auto* cmd = new QUndoCommand(tr("Record sonar extrinsics"));
  new RecordExtrinsicsCommand(doc_, record, cmd);
  stack_->push(cmd);
  stack_->endMacro();
}

bool ExtrinsicsPanel::refine() {
  if (!tuning_ || refine_job_->isRunning()) return false;
  refine_result_->setText(tr("Refining..."));
  return refine_job_->start(tuning_->inputs().result_dir, extrinsics());
}

void ExtrinsicsPanel::showRefined(const sonar::CalibrationResult& r) {
  refined_ = r;
  const sonar::CalibVector v = r.value.vector();
  const std::array<QString, kValues> names{tr("x"),     tr("y"),   tr("z"),           tr("roll"),
                                           tr("pitch"), tr("yaw"), tr("clock offset")};
  const std::array<QString, kValues> units{tr(" m"), tr(" m"), tr(" m"), tr(" °"),
                                           tr(" °"), tr(" °"), tr(" s")};
  QStringList lines;
  lines << (r.converged ? tr("Refined in %1 iterations (%2 s): LiDAR residual RMS %3 m -> %4 m.")
                        : tr("Did not converge in %1 iterations (%2 s): LiDAR residual RMS "
                             "%3 m -> %4 m."))
               .arg(r.iterations)
               .arg(r.wall_s, 0, 'f', 1)
               .arg(r.lidar_rms_start_m, 0, 'f', 4)
               .arg(r.lidar_rms_m, 0, 'f', 4);
  for (int k = 0; k < kValues; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const int decimals = kSpecs[i].decimals + 1;
    if (r.observable[i] && std::isfinite(r.sigma(k)))
      lines << tr("%1: %2 ± %3%4")
                   .arg(names[i])
                   .arg(v(k), 0, 'f', decimals)
                   .arg(r.sigma(k), 0, 'f', decimals)
                   .arg(units[i]);
    else
      lines << tr("%1: %2%3, not constrained (kept)")
                   .arg(names[i])
                   .arg(v(k), 0, 'f', decimals)
                   .arg(units[i]);
  }
  for (const sonar::WeakDirection& w : r.weak)
    lines << tr("Not constrained: %1. %2")
                 .arg(QString::fromStdString(w.description), QString::fromStdString(w.manoeuvre));
  refine_result_->setText(lines.join(QLatin1Char('\n')));
  setEnabledTuning(tuning_ != nullptr);
}

}  // namespace wl::gui
