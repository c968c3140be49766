#pragma once
// The stage interface of the staged reconstruction (docs/architecture.md "Data flow"). Each
// stage is a pure function of its inputs (the scan sequence and upstream stages' results)
// and of its own parameters; the pipeline caches its result in OUT/.cache/<name>-<hash>/
// and runs it again only when that hash changes.
//
// Adding a stage (occupancy, mesh, sonar...): implement Stage in your module, give its
// parameters rows in parameter_table.cpp (with `stage` = your name), and append it to
// defaultStages() in default_stages.cpp. A stage writes its files into ctx.dir only;
// the pipeline publishes outputs() from there into the output folder atomically.
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/common/progress.hpp"
#include "core/io/scan_sequence.hpp"
#include "core/pipeline/parameter_set.hpp"

namespace wl {

enum class ReconstructMode { Online, Offline, Combined };
const char* modeName(ReconstructMode m);
ReconstructMode modeFromName(const std::string& name);  // throws UsageError

// A finished stage (run now or found in the cache).
struct StageRecord {
  std::string name;
  std::string hash;           // 16 hex digits
  std::filesystem::path dir;  // OUT/.cache/<name>-<hash>
  nlohmann::json summary;     // what run() returned (also in dir/stage.json)
  bool cached = false;        // true: found in the cache, not run
  double wall_s = 0;          // this run's time (small when cached)
  double peak_rss_mb = 0;     // peak RSS while the stage ran (VmHWM after a reset)
};

struct StageContext {
  const ParameterSet& params;
  const ScanSequence& scans;
  ReconstructMode mode;
  std::filesystem::path dir;                       // write the stage's files here
  const std::map<std::string, StageRecord>& done;  // upstream results by stage name
  Progress& progress;

  // The record of an upstream stage; throws wl::Error when it did not run.
  const StageRecord& upstream(const std::string& name) const;
};

class Stage {
 public:
  virtual ~Stage() = default;
  virtual std::string name() const = 0;
  // Upstream stages whose results this one reads in this mode (their hashes enter this
  // one's hash): combined mode adds the sonar stage to the occupancy and dense stages.
  virtual std::vector<std::string> inputs(ReconstructMode mode) const = 0;
  // Revision of the stage's algorithm; it enters the cache hash, so bump it whenever a
  // code change alters the stage's output for the same parameters (otherwise existing
  // result folders would keep serving the old output).
  virtual std::string revision() const { return "1"; }
  // Parameter-table stages whose values enter the hash (default: {name()}).
  virtual std::set<std::string> parameterStages() const { return {name()}; }
  // Fingerprint of inputs outside the scan sequence that a parameter names (e.g. the
  // content of trajectory_file); enters the hash. Empty: none.
  virtual std::string externalInputKey(const ParameterSet&) const { return {}; }
  // Checked for every stage that will run, before any runs: an input the stage cannot
  // use is refused at once (InputError), not after the stages before it took minutes.
  virtual void checkInput(const ScanSequence&, const ParameterSet&) const {}
  // Whether the stage runs in this mode with these parameters (e.g. mesher = none).
  virtual bool runsIn(ReconstructMode mode, const ParameterSet& params) const = 0;
  // File names in ctx.dir that the pipeline publishes into the output folder.
  virtual std::vector<std::string> outputs() const = 0;
  // Does the work; returns a JSON summary that goes into report.json stages.<name>.
  // Must call ctx.progress.update() often (cancellation) and throw on failure.
  virtual nlohmann::json run(StageContext& ctx) = 0;
};

// The stages of a standard reconstruction, in execution order (default_stages.cpp).
std::vector<std::unique_ptr<Stage>> defaultStages();

}  // namespace wl
