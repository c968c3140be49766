#pragma once
// The staged reconstruction (seed paper Algorithms 1 and 2; 3 once sonar plugs in).
// Runs the stages of the mode in order; each stage's result is cached in
// OUT/.cache/<stage>-<hash>/ where hash = f(input scans, the stage's parameters, the
// upstream stages' hashes), so a stage re-runs only when one of those changed (changing
// occupancy_threshold never re-runs ICP). Outputs are published into OUT atomically and
// report.json (docs/contract.md keys) is written last.
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/capture/capture_reader.hpp"
#include "core/common/progress.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/pipeline/parameter_set.hpp"
#include "core/pipeline/stage.hpp"

namespace wl {

// In the output folder: the lines third-party libraries printed during the run (only
// when they printed any; core/common/third_party_output.hpp).
inline constexpr const char* kThirdPartyLogFile = "third_party.log";

struct ReconstructOptions {
  std::filesystem::path input;      // mission directory, scan folder or packet capture
  capture::CaptureOptions capture;  // how a packet capture is read (calibration, model, ports)
  std::filesystem::path out_dir;
  ReconstructMode mode = ReconstructMode::Offline;
  ParameterSet params;
  bool use_cache = true;         // false: every stage runs (cache is still written)
  int keep_cache_per_stage = 3;  // older cache folders of a stage are deleted
};

struct ReconstructResult {
  std::vector<StageRecord> stages;  // in execution order
  nlohmann::json report;            // what report.json holds
  std::filesystem::path report_file;
};

// A stage as the next run would meet it (Pipeline::plan): its cache hash and whether the
// output folder's cache already holds that result (then the run re-uses it).
struct StagePlan {
  std::string name;
  std::string hash;     // 16 hex digits, as StageRecord::hash
  bool cached = false;  // OUT/.cache/<name>-<hash>/stage.json holds a finished run
};

class Pipeline {
 public:
  Pipeline();  // defaultStages()
  explicit Pipeline(std::vector<std::unique_ptr<Stage>> stages);
  const std::vector<std::unique_ptr<Stage>>& stages() const { return stages_; }
  ReconstructResult run(const ReconstructOptions& options, Progress& progress) const;
  // What run(options) would do on seq (the input options.input names, already open),
  // without running anything: the stages of the mode in order, with the hashes run()
  // computes. options.use_cache = false makes no stage cached.
  std::vector<StagePlan> plan(const ReconstructOptions& options, const ScanSequence& seq) const;

 private:
  std::vector<std::unique_ptr<Stage>> stages_;
};

// Convenience: Pipeline().run(options, progress).
ReconstructResult reconstruct(const ReconstructOptions& options, Progress& progress);

// Parameters with the input's defaults applied (the mission's sonar extrinsics unless
// set explicitly).
ParameterSet effectiveParameters(const ParameterSet& p, const ScanSequence& seq);

// Hash of what the input holds: every scan's path, size, mtime and time stamp, and
// mission.json (a capture: its options and calibration files too). Any change makes
// every stage stale.
std::uint64_t inputFingerprint(const ScanSequence& seq);

}  // namespace wl
