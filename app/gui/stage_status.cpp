#include "app/gui/stage_status.hpp"

#include <QColor>
#include <QStringList>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "app/gui/reconstruct_job.hpp"
#include "core/pipeline/parameter_table.hpp"
#include "widgets/parameter_panel.hpp"
#include "widgets/parameter_texts.hpp"

namespace wl::gui {
namespace fs = std::filesystem;

namespace {

// Whether OUT/.cache holds any finished result of the stage (another parameter set's).
bool ranBefore(const fs::path& out_dir, const std::string& stage) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out_dir / ".cache", ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() == stage.size() + 17 && n.rfind(stage + "-", 0) == 0 &&
        fs::exists(e.path() / "stage.json", ec))
      return true;
  }
  return false;
}

QString labelOf(const std::string& key) {
  const ParamSpec* s = findParameterSpec(key);
  return s ? widgets::parameterText(s->label) : QString::fromStdString(key);
}

}  // namespace

StageStatus::StageStatus(widgets::ParameterPanel* panel, ReconstructJob* job, QObject* parent)
    : QObject(parent), panel_(panel), job_(job) {
  connect(panel_, &widgets::ParameterPanel::parameterChanged, this,
          [this](const QString& key) { refresh(key.toStdString()); });
  connect(job_, &ReconstructJob::progressChanged, this,
          [this](double, const QString& stage, const QString&) { onProgress(stage); });
  connect(job_, &ReconstructJob::runningChanged, this, [this](bool running) {
    if (running) return;
    running_.clear();
    readShownResult();
    refresh({});
  });
}

StageStatus::~StageStatus() = default;

void StageStatus::setTarget(const fs::path& input, const fs::path& out_dir, ReconstructMode mode) {
  if (input != input_ || !seq_) {
    input_ = input;
    seq_.reset();
    if (!input_.empty()) {
      try {
        seq_.emplace(ScanSequence::open(input_));
      } catch (const std::exception&) {
        // a packet capture or an unreadable folder: the states stay unknown
      }
    }
  }
  if (out_dir != out_dir_ || mode != mode_) because_.clear();
  out_dir_ = out_dir;
  mode_ = mode;
  readShownResult();
  refresh({});
}

void StageStatus::readShownResult() {
  shown_.clear();
  std::ifstream in(out_dir_ / "report.json");
  if (!in) return;
  const nlohmann::json report = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!report.is_object() || !report.contains("stages") || !report["stages"].is_object()) return;
  for (const auto& [name, stage] : report["stages"].items())
    if (stage.is_object() && stage.contains("hash") && stage["hash"].is_string())
      shown_[name] = stage["hash"].get<std::string>();
}

StageState StageStatus::state(const std::string& stage) const {
  const auto it = states_.find(stage);
  return it == states_.end() ? StageState::Unknown : it->second;
}

std::vector<std::string> StageStatus::staleBecause(const std::string& stage) const {
  const auto it = because_.find(stage);
  return it == because_.end() ? std::vector<std::string>{} : it->second;
}

bool StageStatus::outOfDate() const {
  return std::any_of(states_.begin(), states_.end(), [](const auto& s) {
    return s.second == StageState::Stale || s.second == StageState::Cached ||
           s.second == StageState::NotRun;
  });
}

std::vector<std::string> StageStatus::staleStages() const {
  std::vector<std::string> out;
  for (const StagePlan& p : plan_)
    if (!p.cached) out.push_back(p.name);
  return out;
}

void StageStatus::refresh(const std::string& edited_key) {
  std::map<std::string, std::string> old_hash;
  for (const StagePlan& p : plan_) old_hash[p.name] = p.hash;
  const std::map<std::string, StageState> old_state = states_;
  plan_.clear();
  states_.clear();
  if (seq_ && !seq_->empty() && !out_dir_.empty()) {
    ReconstructOptions o;
    o.input = input_;
    o.out_dir = out_dir_;
    o.mode = mode_;
    o.params = panel_->parameters();
    try {
      plan_ = pipeline_.plan(o, *seq_);
    } catch (const std::exception&) {
      plan_.clear();  // e.g. a trajectory file that cannot be read: unknown
    }
  }
  if (!plan_.empty()) {
    for (const std::string& stage : parameterStages())
      if (stage != kStageNone) states_[stage] = StageState::NotInMode;
  }
  for (const StagePlan& p : plan_) {
    const auto shown = shown_.find(p.name);
    if (p.cached && (shown_.empty() || (shown != shown_.end() && shown->second == p.hash))) {
      states_[p.name] = StageState::UpToDate;
      because_.erase(p.name);
      continue;
    }
    const auto before = old_state.find(p.name);
    const StageState was = before == old_state.end() ? StageState::Unknown : before->second;
    const bool was_done = was == StageState::UpToDate;
    StageState s = StageState::NotRun;
    if (p.cached)
      s = StageState::Cached;
    else if (was == StageState::Stale || was == StageState::Cached || was_done ||
             ranBefore(out_dir_, p.name))
      s = StageState::Stale;
    states_[p.name] = s;
    if (s == StageState::NotRun) continue;
    // The edit made it stale, or changed it again while stale: it is one of the reasons.
    const auto h = old_hash.find(p.name);
    if (!edited_key.empty() && (was_done || h == old_hash.end() || h->second != p.hash)) {
      auto& keys = because_[p.name];
      if (std::find(keys.begin(), keys.end(), edited_key) == keys.end()) keys.push_back(edited_key);
    }
  }
  if (!running_.empty()) onProgress(QString::fromStdString(running_));
  show();
  emit changed(QString::fromStdString(edited_key));
}

void StageStatus::onProgress(const QString& stage_name) {
  const std::string stage = stage_name.toStdString();
  const auto it =
      std::find_if(plan_.begin(), plan_.end(), [&](const StagePlan& p) { return p.name == stage; });
  if (it == plan_.end()) return;  // "input", "simulate", "load"
  running_ = stage;
  for (auto p = plan_.begin(); p != it; ++p) states_[p->name] = StageState::UpToDate;
  states_[stage] = StageState::Running;
  show();
}

QString StageStatus::reasons(const std::string& stage) const {
  QStringList labels;
  for (const std::string& key : staleBecause(stage)) labels << labelOf(key);
  return labels.join(QStringLiteral(", "));
}

void StageStatus::show() {
  for (const std::string& stage : parameterStages()) {
    QString text, tip;
    QColor colour(Qt::darkGray);
    switch (state(stage)) {
      case StageState::Unknown:
        break;
      case StageState::NotRun:
        text = tr("Not run yet");
        tip = tr("Reconstruct runs this stage: this result folder has no result of it");
        break;
      case StageState::UpToDate:
        text = tr("Up to date");
        tip =
            tr("The result in the folder was made with these parameters; Reconstruct "
               "re-uses it");
        colour = QColor(0x2e, 0x7d, 0x32);
        break;
      case StageState::Stale: {
        const QString labels = reasons(stage);
        text = labels.isEmpty() ? tr("Stale") : tr("Stale: %1 changed").arg(labels);
        tip =
            tr("Reconstruct runs this stage again (a parameter of it or of a stage before it "
               "changed)");
        colour = QColor(0xb2, 0x5e, 0x00);
        break;
      }
      case StageState::Cached: {
        const QString labels = reasons(stage);
        text = labels.isEmpty() ? tr("Changed, in the cache")
                                : tr("Changed: %1 (in the cache)").arg(labels);
        tip =
            tr("The result shown was made with other parameters; the cache holds this "
               "stage's result for these, so Reconstruct only re-uses it");
        colour = QColor(0x6d, 0x4c, 0x41);
        break;
      }
      case StageState::Running:
        text = tr("Running...");
        colour = QColor(0x15, 0x65, 0xc0);
        break;
      case StageState::NotInMode:
        text = tr("Not part of this run");
        tip =
            tr("The run skips this stage in this mode or with these parameters (sonar: "
               "combined mode only; mesh: not with mesher none)");
        break;
    }
    panel_->setStageStatus(stage, text, colour, tip);
  }
}

}  // namespace wl::gui
